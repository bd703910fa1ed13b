include(GoogleTest)

# One test executable per folder, mirroring the library folders.
function(tessera_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target tessera_${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TESSERA_BINARY="$<TARGET_FILE:tessera>")
  add_dependencies(${target} tessera)
  gtest_discover_tests(${target}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1"
    DISCOVERY_TIMEOUT 60)
endfunction()

tessera_test_folder(device tessera_device)
tessera_test_folder(mesher tessera_mesher)
tessera_test_folder(discretization tessera_discretization Eigen3::Eigen)
tessera_test_folder(physics tessera_physics)
tessera_test_folder(solver tessera_solver PkgConfig::PETSC MPI::MPI_CXX)
tessera_test_folder(io tessera_io nlohmann_json::nlohmann_json PkgConfig::HDF5 MPI::MPI_CXX ${VTK_LIBRARIES})
tessera_test_folder(app tessera_io nlohmann_json::nlohmann_json PkgConfig::HDF5 MPI::MPI_CXX ${VTK_LIBRARIES})
tessera_test_folder(decks tessera_io nlohmann_json::nlohmann_json)
