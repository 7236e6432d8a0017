// Heavy statistical tests (many identifications flown over seeds) run in the optimised build
// only: under the sanitizers each takes one to three minutes, and CI has one hour.  The code
// they exercise runs under the sanitizers in a lighter test of the same kind, named at each
// use of the macro.
#pragma once

#include <gtest/gtest.h>

#ifdef SIMAUV_SANITIZED
#define SIMAUV_HEAVY_TEST() \
  GTEST_SKIP() << "heavy statistical test: runs in the optimised build only (tests/heavy_test.h)"
#else
#define SIMAUV_HEAVY_TEST() static_cast<void>(0)
#endif
