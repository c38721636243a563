#pragma once
// Our own OpenGL loader. Both contexts (OSMesa and a GLFW window) live in one binary, so no code
// may call libOSMesa's exported gl* symbols directly: every GL function we use is a pointer,
// loaded from the current backend's getProcAddress, and the standard names are remapped to those
// pointers by macros (glDrawArrays -> proreff_gl_DrawArrays). Include this header instead of any
// GL header, before them. Dear ImGui's OpenGL3 backend is compiled with `-include` of this file
// and IMGUI_IMPL_OPENGL_LOADER_CUSTOM, so PROREFF_GL_FUNCTIONS covers every call it makes too.
#if defined(__gl_h_) && !defined(PROREFF_GL_API_H)
#error "include renderer/gl_api.h before any other GL header"
#endif
#define PROREFF_GL_API_H

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1  // only so that decltype() below can name the signatures
#endif
#include <GL/gl.h>
#include <GL/glext.h>

// X(name, required): required functions must load or loading throws; optional ones may be null.
#define PROREFF_GL_FUNCTIONS(X)    \
    X(ActiveTexture, 1)            \
    X(AttachShader, 1)             \
    X(BindBuffer, 1)               \
    X(BindFramebuffer, 1)          \
    X(BindRenderbuffer, 1)         \
    X(BindSampler, 1)              \
    X(BindTexture, 1)              \
    X(BindVertexArray, 1)          \
    X(BlendEquation, 1)            \
    X(BlendEquationSeparate, 1)    \
    X(BlendFunc, 1)                \
    X(BlendFuncSeparate, 1)        \
    X(BlitFramebuffer, 1)          \
    X(BufferData, 1)               \
    X(BufferSubData, 1)            \
    X(CheckFramebufferStatus, 1)   \
    X(Clear, 1)                    \
    X(ClearBufferfv, 1)            \
    X(ClearBufferuiv, 1)           \
    X(ClearColor, 1)               \
    X(ClearDepth, 1)               \
    X(ClipControl, 0)              \
    X(CompileShader, 1)            \
    X(CreateProgram, 1)            \
    X(CreateShader, 1)             \
    X(CullFace, 1)                 \
    X(DeleteBuffers, 1)            \
    X(DeleteFramebuffers, 1)       \
    X(DeleteProgram, 1)            \
    X(DeleteRenderbuffers, 1)      \
    X(DeleteShader, 1)             \
    X(DeleteTextures, 1)           \
    X(DeleteVertexArrays, 1)       \
    X(DepthFunc, 1)                \
    X(DepthMask, 1)                \
    X(DetachShader, 1)             \
    X(Disable, 1)                  \
    X(DisableVertexAttribArray, 1) \
    X(DrawArrays, 1)               \
    X(DrawBuffer, 1)               \
    X(DrawBuffers, 1)              \
    X(DrawElements, 1)             \
    X(DrawElementsBaseVertex, 1)   \
    X(Enable, 1)                   \
    X(EnableVertexAttribArray, 1)  \
    X(Finish, 1)                   \
    X(Flush, 1)                    \
    X(FramebufferRenderbuffer, 1)  \
    X(FramebufferTexture2D, 1)     \
    X(GenBuffers, 1)               \
    X(GenFramebuffers, 1)          \
    X(GenRenderbuffers, 1)         \
    X(GenTextures, 1)              \
    X(GenVertexArrays, 1)          \
    X(GetAttribLocation, 1)        \
    X(GetError, 1)                 \
    X(GetIntegerv, 1)              \
    X(GetProgramInfoLog, 1)        \
    X(GetProgramiv, 1)             \
    X(GetShaderInfoLog, 1)         \
    X(GetShaderiv, 1)              \
    X(GetString, 1)                \
    X(GetStringi, 1)               \
    X(GetUniformLocation, 1)       \
    X(IsEnabled, 1)                \
    X(IsProgram, 1)                \
    X(LineWidth, 1)                \
    X(LinkProgram, 1)              \
    X(PixelStorei, 1)              \
    X(PolygonMode, 1)              \
    X(ReadBuffer, 1)               \
    X(ReadPixels, 1)               \
    X(RenderbufferStorage, 1)      \
    X(Scissor, 1)                  \
    X(ShaderSource, 1)             \
    X(TexImage1D, 1)               \
    X(TexImage2D, 1)               \
    X(TexParameteri, 1)            \
    X(TexSubImage2D, 1)            \
    X(Uniform1f, 1)                \
    X(Uniform1i, 1)                \
    X(Uniform2f, 1)                \
    X(Uniform2i, 1)                \
    X(Uniform3f, 1)                \
    X(Uniform4f, 1)                \
    X(UniformMatrix4fv, 1)         \
    X(UseProgram, 1)               \
    X(VertexAttrib1f, 1)           \
    X(VertexAttrib3f, 1)           \
    X(VertexAttribIPointer, 1)     \
    X(VertexAttribPointer, 1)      \
    X(Viewport, 1)

#define PROREFF_GL_DECLARE(name, required) extern decltype(&::gl##name) proreff_gl_##name;
PROREFF_GL_FUNCTIONS(PROREFF_GL_DECLARE)
#undef PROREFF_GL_DECLARE

// The remapping. gl_api.cpp static_asserts that every name of the list above is remapped here.
#define glActiveTexture proreff_gl_ActiveTexture
#define glAttachShader proreff_gl_AttachShader
#define glBindBuffer proreff_gl_BindBuffer
#define glBindFramebuffer proreff_gl_BindFramebuffer
#define glBindRenderbuffer proreff_gl_BindRenderbuffer
#define glBindSampler proreff_gl_BindSampler
#define glBindTexture proreff_gl_BindTexture
#define glBindVertexArray proreff_gl_BindVertexArray
#define glBlendEquation proreff_gl_BlendEquation
#define glBlendEquationSeparate proreff_gl_BlendEquationSeparate
#define glBlendFunc proreff_gl_BlendFunc
#define glBlendFuncSeparate proreff_gl_BlendFuncSeparate
#define glBlitFramebuffer proreff_gl_BlitFramebuffer
#define glBufferData proreff_gl_BufferData
#define glBufferSubData proreff_gl_BufferSubData
#define glCheckFramebufferStatus proreff_gl_CheckFramebufferStatus
#define glClear proreff_gl_Clear
#define glClearBufferfv proreff_gl_ClearBufferfv
#define glClearBufferuiv proreff_gl_ClearBufferuiv
#define glClearColor proreff_gl_ClearColor
#define glClearDepth proreff_gl_ClearDepth
#define glClipControl proreff_gl_ClipControl
#define glCompileShader proreff_gl_CompileShader
#define glCreateProgram proreff_gl_CreateProgram
#define glCreateShader proreff_gl_CreateShader
#define glCullFace proreff_gl_CullFace
#define glDeleteBuffers proreff_gl_DeleteBuffers
#define glDeleteFramebuffers proreff_gl_DeleteFramebuffers
#define glDeleteProgram proreff_gl_DeleteProgram
#define glDeleteRenderbuffers proreff_gl_DeleteRenderbuffers
#define glDeleteShader proreff_gl_DeleteShader
#define glDeleteTextures proreff_gl_DeleteTextures
#define glDeleteVertexArrays proreff_gl_DeleteVertexArrays
#define glDepthFunc proreff_gl_DepthFunc
#define glDepthMask proreff_gl_DepthMask
#define glDetachShader proreff_gl_DetachShader
#define glDisable proreff_gl_Disable
#define glDisableVertexAttribArray proreff_gl_DisableVertexAttribArray
#define glDrawArrays proreff_gl_DrawArrays
#define glDrawBuffer proreff_gl_DrawBuffer
#define glDrawBuffers proreff_gl_DrawBuffers
#define glDrawElements proreff_gl_DrawElements
#define glDrawElementsBaseVertex proreff_gl_DrawElementsBaseVertex
#define glEnable proreff_gl_Enable
#define glEnableVertexAttribArray proreff_gl_EnableVertexAttribArray
#define glFinish proreff_gl_Finish
#define glFlush proreff_gl_Flush
#define glFramebufferRenderbuffer proreff_gl_FramebufferRenderbuffer
#define glFramebufferTexture2D proreff_gl_FramebufferTexture2D
#define glGenBuffers proreff_gl_GenBuffers
#define glGenFramebuffers proreff_gl_GenFramebuffers
#define glGenRenderbuffers proreff_gl_GenRenderbuffers
#define glGenTextures proreff_gl_GenTextures
#define glGenVertexArrays proreff_gl_GenVertexArrays
#define glGetAttribLocation proreff_gl_GetAttribLocation
#define glGetError proreff_gl_GetError
#define glGetIntegerv proreff_gl_GetIntegerv
#define glGetProgramInfoLog proreff_gl_GetProgramInfoLog
#define glGetProgramiv proreff_gl_GetProgramiv
#define glGetShaderInfoLog proreff_gl_GetShaderInfoLog
#define glGetShaderiv proreff_gl_GetShaderiv
#define glGetString proreff_gl_GetString
#define glGetStringi proreff_gl_GetStringi
#define glGetUniformLocation proreff_gl_GetUniformLocation
#define glIsEnabled proreff_gl_IsEnabled
#define glIsProgram proreff_gl_IsProgram
#define glLineWidth proreff_gl_LineWidth
#define glLinkProgram proreff_gl_LinkProgram
#define glPixelStorei proreff_gl_PixelStorei
#define glPolygonMode proreff_gl_PolygonMode
#define glReadBuffer proreff_gl_ReadBuffer
#define glReadPixels proreff_gl_ReadPixels
#define glRenderbufferStorage proreff_gl_RenderbufferStorage
#define glScissor proreff_gl_Scissor
#define glShaderSource proreff_gl_ShaderSource
#define glTexImage1D proreff_gl_TexImage1D
#define glTexImage2D proreff_gl_TexImage2D
#define glTexParameteri proreff_gl_TexParameteri
#define glTexSubImage2D proreff_gl_TexSubImage2D
#define glUniform1f proreff_gl_Uniform1f
#define glUniform1i proreff_gl_Uniform1i
#define glUniform2f proreff_gl_Uniform2f
#define glUniform2i proreff_gl_Uniform2i
#define glUniform3f proreff_gl_Uniform3f
#define glUniform4f proreff_gl_Uniform4f
#define glUniformMatrix4fv proreff_gl_UniformMatrix4fv
#define glUseProgram proreff_gl_UseProgram
#define glVertexAttrib1f proreff_gl_VertexAttrib1f
#define glVertexAttrib3f proreff_gl_VertexAttrib3f
#define glVertexAttribIPointer proreff_gl_VertexAttribIPointer
#define glVertexAttribPointer proreff_gl_VertexAttribPointer
#define glViewport proreff_gl_Viewport

#ifdef __cplusplus
#include <string>
#include <vector>

namespace proreff::gl {

using Proc = void (*)();
using GetProcAddress = Proc (*)(const char* name);

/// Loads every function of PROREFF_GL_FUNCTIONS through getProc for the named backend (a context
/// of it must be current). Throws std::runtime_error listing the required functions not found.
void loadFunctions(GetProcAddress getProc, const std::string& backend);

/// Sets every pointer back to null (loadedBackend() becomes "").
void unloadFunctions();

/// The backend whose functions are loaded now; "" before the first load.
const std::string& loadedBackend();

/// The names (without "gl") of every function the loader manages.
std::vector<std::string> managedFunctions();

/// Throws std::runtime_error naming `what` and the GL error code when glGetError() reports one.
void checkError(const char* what);

}  // namespace proreff::gl
#endif
