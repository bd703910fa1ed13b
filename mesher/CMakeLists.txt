# Sources are globbed so that adding a file needs no edit here.
file(GLOB tessera_mesher_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(tessera_mesher STATIC ${tessera_mesher_sources})
target_include_directories(tessera_mesher PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera_mesher PUBLIC tessera_device PRIVATE CGAL::CGAL)
