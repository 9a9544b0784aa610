# SPDX-License-Identifier: GPL-3.0-or-later
function(cit_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Compatible_intrinsic_triangulations CGAL::Data
                                        cit_support cit_project_flags)
endfunction()

cit_add_example(signpost_delaunay)

# uv_atlas_preview, texture_transfer and landmarks_to_map render PNG files with stb (Debian:
# libstb-dev) and are skipped if stb is absent. They draw with the software renderer of the
# cit_map tool (render_png.h in tools/cit_map/render/, a directory of headers without CGAL): one
# copy of the renderer, which the tool owns, instead of a second one among the examples.
find_path(CIT_STB_INCLUDE_DIR stb/stb_image_write.h)
if(CIT_STB_INCLUDE_DIR)
  foreach(example uv_atlas_preview texture_transfer landmarks_to_map)
    cit_add_example(${example})
    target_include_directories(${example} SYSTEM PRIVATE ${CIT_STB_INCLUDE_DIR})
    target_include_directories(${example} PRIVATE ${PROJECT_SOURCE_DIR}/tools/cit_map/render)
  endforeach()
else()
  message(STATUS "CIT: stb/stb_image_write.h not found (install libstb-dev): uv_atlas_preview, "
                 "texture_transfer and landmarks_to_map skipped")
endif()
