include(GoogleTest)
# Comparisons with theory; tolerances are stated in each test.
# validation/*.cpp run with every `scripts/test`; validation/long/*.cpp
# (mesh-convergence studies of the 3D decks, many minutes) carry the ctest
# label "long" and run with `scripts/test --long`.
file(GLOB theory_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/theory/*.cpp)
add_library(tessera_theory STATIC ${theory_sources})
target_include_directories(tessera_theory PUBLIC ${PROJECT_SOURCE_DIR})

function(tessera_validation_suite target glob label)
  file(GLOB sources CONFIGURE_DEPENDS ${glob})
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE tessera_io tessera_theory PkgConfig::PETSC MPI::MPI_CXX
    GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${target}
    # (one ENVIRONMENT entry: a list would be split into properties;
    # scripts/test exports OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 as well)
    PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1" LABELS ${label}
    DISCOVERY_TIMEOUT 60)
endfunction()

tessera_validation_suite(tessera_validation ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp validation)
tessera_validation_suite(tessera_validation_long ${CMAKE_CURRENT_SOURCE_DIR}/long/*.cpp long)
