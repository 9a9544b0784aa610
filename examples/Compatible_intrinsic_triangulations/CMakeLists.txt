# SPDX-License-Identifier: GPL-3.0-or-later
function(cit_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Compatible_intrinsic_triangulations CGAL::Data
                                        cit_project_flags)
endfunction()

cit_add_example(signpost_delaunay)
cit_add_example(cit_map)
cit_add_example(landmarks_to_map)

# uv_atlas_preview renders PNG files with stb (Debian: libstb-dev); skipped if stb is absent.
find_path(CIT_STB_INCLUDE_DIR stb/stb_image_write.h)
if(CIT_STB_INCLUDE_DIR)
  cit_add_example(uv_atlas_preview)
  target_include_directories(uv_atlas_preview SYSTEM PRIVATE ${CIT_STB_INCLUDE_DIR})
else()
  message(STATUS "CIT: stb/stb_image_write.h not found (install libstb-dev): uv_atlas_preview skipped")
endif()
