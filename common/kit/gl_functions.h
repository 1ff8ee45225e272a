/* Generated once from the list in the X-macro below; edit both together. */
#ifndef BL_GL_FUNCTIONS_H
#define BL_GL_FUNCTIONS_H

/* X(PFN type, name, required) for every GL function the project calls. */
#define BL_GL_FUNCTIONS(X)                                                                                             \
    X(PFNGLCLEARPROC, glClear, 1)                                                                                      \
    X(PFNGLCLEARCOLORPROC, glClearColor, 1)                                                                            \
    X(PFNGLCLEARDEPTHPROC, glClearDepth, 1)                                                                            \
    X(PFNGLCLEARSTENCILPROC, glClearStencil, 1)                                                                        \
    X(PFNGLENABLEPROC, glEnable, 1)                                                                                    \
    X(PFNGLDISABLEPROC, glDisable, 1)                                                                                  \
    X(PFNGLISENABLEDPROC, glIsEnabled, 1)                                                                              \
    X(PFNGLVIEWPORTPROC, glViewport, 1)                                                                                \
    X(PFNGLSCISSORPROC, glScissor, 1)                                                                                  \
    X(PFNGLDEPTHFUNCPROC, glDepthFunc, 1)                                                                              \
    X(PFNGLDEPTHMASKPROC, glDepthMask, 1)                                                                              \
    X(PFNGLDEPTHRANGEPROC, glDepthRange, 1)                                                                            \
    X(PFNGLCOLORMASKPROC, glColorMask, 1)                                                                              \
    X(PFNGLCULLFACEPROC, glCullFace, 1)                                                                                \
    X(PFNGLFRONTFACEPROC, glFrontFace, 1)                                                                              \
    X(PFNGLPOLYGONOFFSETPROC, glPolygonOffset, 1)                                                                      \
    X(PFNGLBLENDFUNCPROC, glBlendFunc, 1)                                                                              \
    X(PFNGLSTENCILFUNCPROC, glStencilFunc, 1)                                                                          \
    X(PFNGLSTENCILOPPROC, glStencilOp, 1)                                                                              \
    X(PFNGLSTENCILMASKPROC, glStencilMask, 1)                                                                          \
    X(PFNGLREADPIXELSPROC, glReadPixels, 1)                                                                            \
    X(PFNGLPIXELSTOREIPROC, glPixelStorei, 1)                                                                          \
    X(PFNGLGETINTEGERVPROC, glGetIntegerv, 1)                                                                          \
    X(PFNGLGETFLOATVPROC, glGetFloatv, 1)                                                                              \
    X(PFNGLGETBOOLEANVPROC, glGetBooleanv, 1)                                                                          \
    X(PFNGLGETSTRINGPROC, glGetString, 1)                                                                              \
    X(PFNGLGETSTRINGIPROC, glGetStringi, 1)                                                                            \
    X(PFNGLGETERRORPROC, glGetError, 1)                                                                                \
    X(PFNGLFINISHPROC, glFinish, 1)                                                                                    \
    X(PFNGLFLUSHPROC, glFlush, 1)                                                                                      \
    X(PFNGLDRAWARRAYSPROC, glDrawArrays, 1)                                                                            \
    X(PFNGLDRAWELEMENTSPROC, glDrawElements, 1)                                                                        \
    X(PFNGLGENTEXTURESPROC, glGenTextures, 1)                                                                          \
    X(PFNGLDELETETEXTURESPROC, glDeleteTextures, 1)                                                                    \
    X(PFNGLBINDTEXTUREPROC, glBindTexture, 1)                                                                          \
    X(PFNGLTEXIMAGE2DPROC, glTexImage2D, 1)                                                                            \
    X(PFNGLTEXSUBIMAGE2DPROC, glTexSubImage2D, 1)                                                                      \
    X(PFNGLTEXIMAGE3DPROC, glTexImage3D, 1)                                                                            \
    X(PFNGLTEXSUBIMAGE3DPROC, glTexSubImage3D, 1)                                                                      \
    X(PFNGLTEXPARAMETERIPROC, glTexParameteri, 1)                                                                      \
    X(PFNGLTEXPARAMETERFPROC, glTexParameterf, 1)                                                                      \
    X(PFNGLTEXPARAMETERIVPROC, glTexParameteriv, 1)                                                                    \
    X(PFNGLACTIVETEXTUREPROC, glActiveTexture, 1)                                                                      \
    X(PFNGLGENERATEMIPMAPPROC, glGenerateMipmap, 1)                                                                    \
    X(PFNGLBLENDCOLORPROC, glBlendColor, 1)                                                                            \
    X(PFNGLBLENDEQUATIONPROC, glBlendEquation, 1)                                                                      \
    X(PFNGLBLENDFUNCSEPARATEPROC, glBlendFuncSeparate, 1)                                                              \
    X(PFNGLBLENDEQUATIONSEPARATEPROC, glBlendEquationSeparate, 1)                                                      \
    X(PFNGLCREATESHADERPROC, glCreateShader, 1)                                                                        \
    X(PFNGLSHADERSOURCEPROC, glShaderSource, 1)                                                                        \
    X(PFNGLCOMPILESHADERPROC, glCompileShader, 1)                                                                      \
    X(PFNGLGETSHADERIVPROC, glGetShaderiv, 1)                                                                          \
    X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog, 1)                                                                \
    X(PFNGLDELETESHADERPROC, glDeleteShader, 1)                                                                        \
    X(PFNGLCREATEPROGRAMPROC, glCreateProgram, 1)                                                                      \
    X(PFNGLATTACHSHADERPROC, glAttachShader, 1)                                                                        \
    X(PFNGLLINKPROGRAMPROC, glLinkProgram, 1)                                                                          \
    X(PFNGLGETPROGRAMIVPROC, glGetProgramiv, 1)                                                                        \
    X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog, 1)                                                              \
    X(PFNGLDELETEPROGRAMPROC, glDeleteProgram, 1)                                                                      \
    X(PFNGLUSEPROGRAMPROC, glUseProgram, 1)                                                                            \
    X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation, 1)                                                            \
    X(PFNGLGETACTIVEUNIFORMPROC, glGetActiveUniform, 1)                                                                \
    X(PFNGLGETUNIFORMFVPROC, glGetUniformfv, 1)                                                                        \
    X(PFNGLUNIFORM1IPROC, glUniform1i, 1)                                                                              \
    X(PFNGLUNIFORM1FPROC, glUniform1f, 1)                                                                              \
    X(PFNGLUNIFORM2FPROC, glUniform2f, 1)                                                                              \
    X(PFNGLUNIFORM3FPROC, glUniform3f, 1)                                                                              \
    X(PFNGLUNIFORM4FPROC, glUniform4f, 1)                                                                              \
    X(PFNGLUNIFORM1FVPROC, glUniform1fv, 1)                                                                            \
    X(PFNGLUNIFORM3FVPROC, glUniform3fv, 1)                                                                            \
    X(PFNGLUNIFORM4FVPROC, glUniform4fv, 1)                                                                            \
    X(PFNGLUNIFORMMATRIX3FVPROC, glUniformMatrix3fv, 1)                                                                \
    X(PFNGLUNIFORMMATRIX4FVPROC, glUniformMatrix4fv, 1)                                                                \
    X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation, 1)                                                            \
    X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer, 1)                                                          \
    X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray, 1)                                                  \
    X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, glDisableVertexAttribArray, 1)                                                \
    X(PFNGLGENBUFFERSPROC, glGenBuffers, 1)                                                                            \
    X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers, 1)                                                                      \
    X(PFNGLBINDBUFFERPROC, glBindBuffer, 1)                                                                            \
    X(PFNGLBUFFERDATAPROC, glBufferData, 1)                                                                            \
    X(PFNGLBUFFERSUBDATAPROC, glBufferSubData, 1)                                                                      \
    X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays, 1)                                                                  \
    X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays, 1)                                                            \
    X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray, 1)                                                                  \
    X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers, 1)                                                                  \
    X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers, 1)                                                            \
    X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer, 1)                                                                  \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, glFramebufferTexture2D, 1)                                                        \
    X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer, 1)                                                  \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus, 1)                                                    \
    X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers, 1)                                                                \
    X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers, 1)                                                          \
    X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer, 1)                                                                \
    X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage, 1)                                                          \
    X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer, 1)                                                                  \
    X(PFNGLREADBUFFERPROC, glReadBuffer, 1)                                                                            \
    X(PFNGLDRAWBUFFERPROC, glDrawBuffer, 1)                                                                            \
    X(PFNGLDRAWBUFFERSPROC, glDrawBuffers, 1)                                                                          \
    X(PFNGLGENQUERIESPROC, glGenQueries, 1)                                                                            \
    X(PFNGLDELETEQUERIESPROC, glDeleteQueries, 1)                                                                      \
    X(PFNGLBEGINQUERYPROC, glBeginQuery, 1)                                                                            \
    X(PFNGLENDQUERYPROC, glEndQuery, 1)                                                                                \
    X(PFNGLGETQUERYOBJECTIVPROC, glGetQueryObjectiv, 1)                                                                \
    X(PFNGLGETQUERYOBJECTUI64VPROC, glGetQueryObjectui64v, 1)                                                          \
    X(PFNGLQUERYCOUNTERPROC, glQueryCounter, 1)                                                                        \
    X(PFNGLISPROGRAMPROC, glIsProgram, 1)                                                                              \
    X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample, 1)                                    \
    X(PFNGLGETRENDERBUFFERPARAMETERIVPROC, glGetRenderbufferParameteriv, 1)                                            \
    X(PFNGLTEXIMAGE2DMULTISAMPLEPROC, glTexImage2DMultisample, 0)                                                      \
    X(PFNGLGENSAMPLERSPROC, glGenSamplers, 1)                                                                          \
    X(PFNGLDELETESAMPLERSPROC, glDeleteSamplers, 1)                                                                    \
    X(PFNGLBINDSAMPLERPROC, glBindSampler, 1)                                                                          \
    X(PFNGLSAMPLERPARAMETERIPROC, glSamplerParameteri, 1)                                                              \
    X(PFNGLSAMPLERPARAMETERFPROC, glSamplerParameterf, 1)                                                              \
    X(PFNGLISSAMPLERPROC, glIsSampler, 1)                                                                              \
    X(PFNGLISTEXTUREPROC, glIsTexture, 1)                                                                              \
    X(PFNGLDEBUGMESSAGECALLBACKPROC, glDebugMessageCallback, 0)                                                        \
    X(PFNGLPUSHDEBUGGROUPPROC, glPushDebugGroup, 0)                                                                    \
    X(PFNGLPOPDEBUGGROUPPROC, glPopDebugGroup, 0)                                                                      \
    X(PFNGLOBJECTLABELPROC, glObjectLabel, 0)

/* Calls go through the loader's pointers (bl_glX), so nothing links libGL. */
#define glClear bl_glClear
#define glSamplerParameterf bl_glSamplerParameterf
#define glSamplerParameteri bl_glSamplerParameteri
#define glBindSampler bl_glBindSampler
#define glDeleteSamplers bl_glDeleteSamplers
#define glGenSamplers bl_glGenSamplers
#define glTexImage2DMultisample bl_glTexImage2DMultisample
#define glGetRenderbufferParameteriv bl_glGetRenderbufferParameteriv
#define glRenderbufferStorageMultisample bl_glRenderbufferStorageMultisample
#define glIsProgram bl_glIsProgram
#define glIsSampler bl_glIsSampler
#define glIsTexture bl_glIsTexture
#define glClearColor bl_glClearColor
#define glClearDepth bl_glClearDepth
#define glClearStencil bl_glClearStencil
#define glEnable bl_glEnable
#define glDisable bl_glDisable
#define glIsEnabled bl_glIsEnabled
#define glViewport bl_glViewport
#define glScissor bl_glScissor
#define glDepthFunc bl_glDepthFunc
#define glDepthMask bl_glDepthMask
#define glDepthRange bl_glDepthRange
#define glColorMask bl_glColorMask
#define glCullFace bl_glCullFace
#define glFrontFace bl_glFrontFace
#define glPolygonOffset bl_glPolygonOffset
#define glBlendFunc bl_glBlendFunc
#define glStencilFunc bl_glStencilFunc
#define glStencilOp bl_glStencilOp
#define glStencilMask bl_glStencilMask
#define glReadPixels bl_glReadPixels
#define glPixelStorei bl_glPixelStorei
#define glGetIntegerv bl_glGetIntegerv
#define glGetFloatv bl_glGetFloatv
#define glGetBooleanv bl_glGetBooleanv
#define glGetString bl_glGetString
#define glGetStringi bl_glGetStringi
#define glGetError bl_glGetError
#define glFinish bl_glFinish
#define glFlush bl_glFlush
#define glDrawArrays bl_glDrawArrays
#define glDrawElements bl_glDrawElements
#define glGenTextures bl_glGenTextures
#define glDeleteTextures bl_glDeleteTextures
#define glBindTexture bl_glBindTexture
#define glTexImage2D bl_glTexImage2D
#define glTexSubImage2D bl_glTexSubImage2D
#define glTexImage3D bl_glTexImage3D
#define glTexSubImage3D bl_glTexSubImage3D
#define glTexParameteri bl_glTexParameteri
#define glTexParameterf bl_glTexParameterf
#define glTexParameteriv bl_glTexParameteriv
#define glActiveTexture bl_glActiveTexture
#define glGenerateMipmap bl_glGenerateMipmap
#define glBlendColor bl_glBlendColor
#define glBlendEquation bl_glBlendEquation
#define glBlendFuncSeparate bl_glBlendFuncSeparate
#define glBlendEquationSeparate bl_glBlendEquationSeparate
#define glCreateShader bl_glCreateShader
#define glShaderSource bl_glShaderSource
#define glCompileShader bl_glCompileShader
#define glGetShaderiv bl_glGetShaderiv
#define glGetShaderInfoLog bl_glGetShaderInfoLog
#define glDeleteShader bl_glDeleteShader
#define glCreateProgram bl_glCreateProgram
#define glAttachShader bl_glAttachShader
#define glLinkProgram bl_glLinkProgram
#define glGetProgramiv bl_glGetProgramiv
#define glGetProgramInfoLog bl_glGetProgramInfoLog
#define glDeleteProgram bl_glDeleteProgram
#define glUseProgram bl_glUseProgram
#define glGetUniformLocation bl_glGetUniformLocation
#define glGetActiveUniform bl_glGetActiveUniform
#define glGetUniformfv bl_glGetUniformfv
#define glUniform1i bl_glUniform1i
#define glUniform1f bl_glUniform1f
#define glUniform2f bl_glUniform2f
#define glUniform3f bl_glUniform3f
#define glUniform4f bl_glUniform4f
#define glUniform1fv bl_glUniform1fv
#define glUniform3fv bl_glUniform3fv
#define glUniform4fv bl_glUniform4fv
#define glUniformMatrix3fv bl_glUniformMatrix3fv
#define glUniformMatrix4fv bl_glUniformMatrix4fv
#define glBindAttribLocation bl_glBindAttribLocation
#define glVertexAttribPointer bl_glVertexAttribPointer
#define glEnableVertexAttribArray bl_glEnableVertexAttribArray
#define glDisableVertexAttribArray bl_glDisableVertexAttribArray
#define glGenBuffers bl_glGenBuffers
#define glDeleteBuffers bl_glDeleteBuffers
#define glBindBuffer bl_glBindBuffer
#define glBufferData bl_glBufferData
#define glBufferSubData bl_glBufferSubData
#define glGenVertexArrays bl_glGenVertexArrays
#define glDeleteVertexArrays bl_glDeleteVertexArrays
#define glBindVertexArray bl_glBindVertexArray
#define glGenFramebuffers bl_glGenFramebuffers
#define glDeleteFramebuffers bl_glDeleteFramebuffers
#define glBindFramebuffer bl_glBindFramebuffer
#define glFramebufferTexture2D bl_glFramebufferTexture2D
#define glFramebufferRenderbuffer bl_glFramebufferRenderbuffer
#define glCheckFramebufferStatus bl_glCheckFramebufferStatus
#define glGenRenderbuffers bl_glGenRenderbuffers
#define glDeleteRenderbuffers bl_glDeleteRenderbuffers
#define glBindRenderbuffer bl_glBindRenderbuffer
#define glRenderbufferStorage bl_glRenderbufferStorage
#define glBlitFramebuffer bl_glBlitFramebuffer
#define glReadBuffer bl_glReadBuffer
#define glDrawBuffer bl_glDrawBuffer
#define glDrawBuffers bl_glDrawBuffers
#define glGenQueries bl_glGenQueries
#define glDeleteQueries bl_glDeleteQueries
#define glBeginQuery bl_glBeginQuery
#define glEndQuery bl_glEndQuery
#define glGetQueryObjectiv bl_glGetQueryObjectiv
#define glGetQueryObjectui64v bl_glGetQueryObjectui64v
#define glQueryCounter bl_glQueryCounter
#define glDebugMessageCallback bl_glDebugMessageCallback
#define glPushDebugGroup bl_glPushDebugGroup
#define glPopDebugGroup bl_glPopDebugGroup
#define glObjectLabel bl_glObjectLabel

#endif
