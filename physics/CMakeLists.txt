# Sources are globbed so that adding a file needs no edit here.
file(GLOB tessera_physics_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(tessera_physics STATIC ${tessera_physics_sources})
target_include_directories(tessera_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_physics PUBLIC tessera_discretization)
