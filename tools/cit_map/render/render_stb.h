// SPDX-License-Identifier: GPL-3.0-or-later
//
// The stb image reader and writer for the renderer (render_png.h). Unless
// CIT_RENDER_PNG_EXTERNAL_STB is defined, both stb implementations are compiled here as static
// functions, once per translation unit (inside the include guard), so that a program may include
// the renderer from several source files without duplicate symbols; this header must then be the
// first inclusion of the stb headers in its translation unit. Define CIT_RENDER_PNG_EXTERNAL_STB
// to use implementations compiled elsewhere (for instance by linking libstb).

#ifndef CIT_RENDER_STB_H
#define CIT_RENDER_STB_H

#ifndef CIT_RENDER_PNG_EXTERNAL_STB
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_BMP
#define STBI_ONLY_TGA
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#endif

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#endif
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#ifndef CIT_RENDER_PNG_EXTERNAL_STB
#undef STB_IMAGE_IMPLEMENTATION
#undef STB_IMAGE_WRITE_IMPLEMENTATION
#endif

#endif // CIT_RENDER_STB_H
