# Sources are globbed so that adding a file needs no edit here.
file(GLOB tessera_io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(tessera_io STATIC ${tessera_io_sources})
target_include_directories(tessera_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_io PUBLIC tessera_solver PRIVATE tomlplusplus::tomlplusplus muparser::muparser nlohmann_json::nlohmann_json PkgConfig::HDF5 MPI::MPI_CXX ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS tessera_io MODULES ${VTK_LIBRARIES})
