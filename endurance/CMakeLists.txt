simauv_add_library(endurance)
target_link_libraries(simauv_endurance PUBLIC simauv_core PRIVATE simauv_optimize Threads::Threads)
# missions/ reads and writes endurance's types (study_reader, study_risk_io) and calls their
# checks and names (Distribution::IsValid, LawName): it links the library, not only its headers.
target_link_libraries(simauv_missions PUBLIC simauv_endurance)

# MPI (optional): `mpirun -n N simauv endurance STUDY.yaml` splits a risk study's samples
# across ranks (endurance/README.md §9).  Without MPI the stub says it is absent.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(simauv_endurance_mpi STATIC mpi/risk_mpi.cc mpi/risk_mpi.h)
  target_link_libraries(simauv_endurance_mpi PUBLIC simauv_endurance PRIVATE MPI::MPI_CXX)
  message(STATUS "simauv: MPI found (${MPI_CXX_LIBRARIES}); mpirun runs risk studies across ranks")
else()
  add_library(simauv_endurance_mpi STATIC mpi/risk_mpi_absent.cc mpi/risk_mpi.h)
  target_link_libraries(simauv_endurance_mpi PUBLIC simauv_endurance)
  message(STATUS "simauv: no MPI found; risk studies run in one process")
endif()
add_library(simauv::endurance_mpi ALIAS simauv_endurance_mpi)
target_include_directories(simauv_endurance_mpi PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
set(SIMAUV_HAVE_MPI ${MPI_CXX_FOUND} PARENT_SCOPE)
