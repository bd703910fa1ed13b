# Sources are globbed so that adding a file needs no edit here.
file(GLOB tessera_discretization_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(tessera_discretization STATIC ${tessera_discretization_sources})
target_include_directories(tessera_discretization PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_discretization PUBLIC tessera_mesher)
