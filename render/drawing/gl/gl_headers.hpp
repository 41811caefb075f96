// The one place the OpenGL headers are included, so every file sees the
// same declarations. GL_GLEXT_PROTOTYPES declares the GL 2.0+ entry points
// (shaders, framebuffer objects) as functions: libOSMesa exports all of them
// and dispatches to the current context, so no OSMesaGetProcAddress is
// needed. Link OSMesa and never libGL: a libGL ahead of it takes the calls,
// has no current context, and the image comes out black.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
// osmesa.h includes GL/gl.h, which includes GL/glext.h.
