include(GoogleTest)
# Comparisons with theory; tolerances are stated in each test.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB theory_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/theory/*.cpp)
if(sources)
  add_executable(tessera_validation ${sources} ${theory_sources})
  target_link_libraries(tessera_validation PRIVATE tessera_io PkgConfig::PETSC MPI::MPI_CXX
    GTest::gtest GTest::gtest_main)
  target_include_directories(tessera_validation PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(tessera_validation PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(tessera_validation
    PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1"
    DISCOVERY_TIMEOUT 60)
endif()
