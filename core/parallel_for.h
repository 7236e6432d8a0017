// A pool of worker threads over n independent items that stops on SIGINT / SIGTERM
// (core/stop_request.h) and never lets an exception leave a thread.
#pragma once

#include <functional>

namespace simauv {

/// Runs body(i) for every i in [0, n) on `threads` threads (<= 1: on the calling thread),
/// items handed out in order.  A worker takes no new item once a stop signal has arrived or
/// a body has thrown.  After every worker has joined: Interrupted if a stop signal arrived,
/// else the first exception a body threw is rethrown here, on the calling thread.
void ParallelFor(int n, int threads, const std::function<void(int)>& body);

}  // namespace simauv
