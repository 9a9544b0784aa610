# SPDX-License-Identifier: GPL-3.0-or-later
# cit_map, the command-line program of the package. Only cit_map.cpp includes the package (and
# with it CGAL and the optimizer): the stages of a run are headers it includes. The other
# translation units include neither, so that they compile in parallel with it: the command line
# (options.cpp, help.cpp, also fuzzed on its own), the stop signals, the output directory, the
# statistics table of the report, and the renderer (pictures.cpp with the headers of render/,
# which test_overlay, test_texture_io and the example-data generator share).
add_executable(cit_map cit_map.cpp options.cpp help.cpp stop_signals.cpp output_dir.cpp
                       statistics.cpp pictures.cpp)
target_link_libraries(cit_map PRIVATE CGAL::Compatible_intrinsic_triangulations CGAL::Data
                                      cit_support nlohmann_json::nlohmann_json cit_project_flags)
target_include_directories(cit_map PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/render)
install(TARGETS cit_map)

# With stb (Debian: libstb-dev) cit_map writes PNG pictures (--render, energy.png) and checker
# textures; without it those options are refused (CIT_HAVE_STB unset).
find_path(CIT_STB_INCLUDE_DIR stb/stb_image_write.h)
if(CIT_STB_INCLUDE_DIR)
  target_include_directories(cit_map SYSTEM PRIVATE ${CIT_STB_INCLUDE_DIR})
  target_compile_definitions(cit_map PRIVATE CIT_HAVE_STB)
else()
  message(STATUS "CIT: stb/stb_image_write.h not found (install libstb-dev): cit_map without "
                 "--render, energy.png and checker textures")
endif()
