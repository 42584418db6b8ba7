// GL 3.3+ core entry points loaded at run time through OSMesaGetProcAddress, so the program never links
// libGL (with libGL first in the link line, OSMesa contexts silently draw nothing; DESIGN.md section 5).
#pragma once

#include <GL/glcorearb.h>

namespace simloc::render::internal {

#define SIMLOC_GL_FUNCTIONS(X)                                                             \
  X(PFNGLGETSTRINGPROC, GetString)                                                         \
  X(PFNGLGETERRORPROC, GetError)                                                           \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                                     \
  X(PFNGLVIEWPORTPROC, Viewport)                                                           \
  X(PFNGLENABLEPROC, Enable)                                                               \
  X(PFNGLDISABLEPROC, Disable)                                                             \
  X(PFNGLCULLFACEPROC, CullFace)                                                           \
  X(PFNGLFRONTFACEPROC, FrontFace)                                                         \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                                         \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                                         \
  X(PFNGLCOLORMASKPROC, ColorMask)                                                         \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                                 \
  X(PFNGLCLEARPROC, Clear)                                                                 \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                                       \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                                       \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                                                 \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                                       \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                                       \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                                     \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                                       \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                                     \
  X(PFNGLFINISHPROC, Finish)                                                               \
  X(PFNGLFLUSHPROC, Flush)                                                                 \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                                       \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                                 \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                                       \
  X(PFNGLBUFFERDATAPROC, BufferData)                                                       \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                                 \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                             \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                                       \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                             \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                             \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                                     \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                                   \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                                       \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                                     \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                               \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                                     \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                                 \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                                       \
  X(PFNGLGETTEXIMAGEPROC, GetTexImage)                                                     \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                                 \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                                               \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                                               \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                             \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                                       \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                             \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                                   \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                             \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                               \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                           \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                                     \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                           \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                                                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                                   \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                                   \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                                 \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                                     \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                                 \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                                 \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                                   \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                                     \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                                   \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                                         \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                                       \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                                       \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                                         \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                                         \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                                         \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                                         \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv)                                                       \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                                       \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                                           \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)

struct GlApi {
#define SIMLOC_GL_DECLARE(type, name) type name = nullptr;
  SIMLOC_GL_FUNCTIONS(SIMLOC_GL_DECLARE)
#undef SIMLOC_GL_DECLARE
};

// Fills every entry from the current OSMesa context; throws std::runtime_error naming a missing function.
GlApi LoadGlApi();

}  // namespace simloc::render::internal
