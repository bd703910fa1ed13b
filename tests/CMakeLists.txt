include(GoogleTest)

# One test executable per folder, mirroring the library folders. Every
# argument after the folder is a library to link, but for LABELLED FILTER
# LABEL: the tests matching the gtest filter FILTER get the CTest label
# LABEL (ctest -L LABEL runs just them); and WITHOUT_BINARY: the tests never
# run the tessera binary, so building them does not build it (the mesher's
# tests alone in build-debug/, scripts/test-debug).
function(tessera_test_folder folder)
  cmake_parse_arguments(PARSE_ARGV 1 arg "WITHOUT_BINARY" "" "LABELLED")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)
    return()
  endif()
  set(target tessera_${folder}_tests)
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${arg_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE
    TESSERA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TESSERA_BINARY="$<TARGET_FILE:tessera>")
  if(NOT arg_WITHOUT_BINARY)
    add_dependencies(${target} tessera)
  endif()
  if(arg_LABELLED)
    list(GET arg_LABELLED 0 filter)
    list(GET arg_LABELLED 1 label)
    gtest_discover_tests(${target} TEST_FILTER "${filter}"
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
      PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1" LABELS ${label}
      DISCOVERY_TIMEOUT 60)
    set(filter "-${filter}")
  else()
    set(filter "*")
  endif()
  gtest_discover_tests(${target} TEST_FILTER "${filter}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1"
    DISCOVERY_TIMEOUT 60)
endfunction()

# The structure families the mesher is tested on (tests/common/structures.hpp),
# shared by the mesher tests and the stress run (scripts/stress).
add_library(tessera_test_structures STATIC ${CMAKE_CURRENT_SOURCE_DIR}/common/structures.cpp)
target_link_libraries(tessera_test_structures PUBLIC tessera_mesher)
target_include_directories(tessera_test_structures PUBLIC ${PROJECT_SOURCE_DIR})
add_executable(tessera_stress ${CMAKE_CURRENT_SOURCE_DIR}/stress/stress_structures.cpp)
target_link_libraries(tessera_stress PRIVATE tessera_test_structures)

tessera_test_folder(device tessera_device)
tessera_test_folder(mesher tessera_mesher tessera_test_structures WITHOUT_BINARY)
tessera_test_folder(discretization tessera_discretization Eigen3::Eigen)
tessera_test_folder(physics tessera_physics)
tessera_test_folder(solver tessera_solver PkgConfig::PETSC MPI::MPI_CXX)
tessera_test_folder(io tessera_io nlohmann_json::nlohmann_json PkgConfig::HDF5 MPI::MPI_CXX ${VTK_LIBRARIES})
tessera_test_folder(app tessera_io nlohmann_json::nlohmann_json PkgConfig::HDF5 MPI::MPI_CXX ${VTK_LIBRARIES})
# One CTest per deck of decks/, labelled "deck" (tests/decks/every_deck_test.cpp):
# ctest -L deck runs them all, ctest -R 'EveryDeck.*/pn_diode( |$)' one.
tessera_test_folder(decks tessera_io nlohmann_json::nlohmann_json
  LABELLED "*EveryDeck.*" deck)

# Comments cite the design inside the repository, by headings it has.
add_test(NAME DesignReferences COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-design-refs)
add_test(NAME Formatting COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
