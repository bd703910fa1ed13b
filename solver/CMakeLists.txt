# Sources are globbed so that adding a file needs no edit here.
file(GLOB tessera_solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(tessera_solver STATIC ${tessera_solver_sources})
target_include_directories(tessera_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_solver PUBLIC tessera_physics PRIVATE PkgConfig::PETSC MPI::MPI_CXX)
