file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tessera ${app_sources})
target_include_directories(tessera PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(tessera PRIVATE tessera_io CLI11::CLI11)
# --plots runs the source tree's script unless TESSERA_PLOTS_SCRIPT says otherwise (app/plots.hpp).
target_compile_definitions(tessera PRIVATE
  TESSERA_PLOTS_SCRIPT_DEFAULT="${PROJECT_SOURCE_DIR}/tools/plots/tessera_plots.py")
