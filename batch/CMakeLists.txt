# herbert::batch: many trials of one scenario in worker processes (or over Open MPI ranks),
# their results in SQLite, and the tables made from them (herbert batch, merge, report, ablate).
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
# Open MPI (libopenmpi-dev): only initialised when herbert runs under mpirun.
find_package(MPI REQUIRED COMPONENTS C)

file(GLOB herbert_batch_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(herbert_batch STATIC ${herbert_batch_sources})
add_library(herbert::batch ALIAS herbert_batch)
target_include_directories(herbert_batch PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(herbert_batch
  PUBLIC herbert::sim nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::SQLITE3 PkgConfig::XXHASH MPI::MPI_C herbert::warnings)
# The C API only: Open MPI's mpi.h would otherwise pull in its C++ bindings, which need libmpi_cxx.
target_compile_definitions(herbert_batch PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
