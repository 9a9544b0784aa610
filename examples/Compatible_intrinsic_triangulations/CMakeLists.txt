# SPDX-License-Identifier: GPL-3.0-or-later
function(cit_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Compatible_intrinsic_triangulations CGAL::Data
                                        cit_project_flags)
endfunction()

cit_add_example(signpost_delaunay)
cit_add_example(cit_map)
install(TARGETS cit_map)

# uv_atlas_preview, texture_transfer and landmarks_to_map render PNG files with stb (Debian: libstb-dev) and are
# skipped if stb is absent; cit_map then builds without its PNG outputs (CIT_HAVE_STB unset).
find_path(CIT_STB_INCLUDE_DIR stb/stb_image_write.h)
if(CIT_STB_INCLUDE_DIR)
  foreach(example uv_atlas_preview texture_transfer landmarks_to_map)
    cit_add_example(${example})
    target_include_directories(${example} SYSTEM PRIVATE ${CIT_STB_INCLUDE_DIR})
  endforeach()
  target_include_directories(cit_map SYSTEM PRIVATE ${CIT_STB_INCLUDE_DIR})
  target_compile_definitions(cit_map PRIVATE CIT_HAVE_STB)
else()
  message(STATUS "CIT: stb/stb_image_write.h not found (install libstb-dev): uv_atlas_preview, "
                 "texture_transfer and landmarks_to_map skipped, cit_map without --render and checker textures")
endif()
