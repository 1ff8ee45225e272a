/* GL 3.3 core loader: only the functions the project calls (gl_functions.h). */
#ifndef BL_GL_H
#define BL_GL_H

#include <stdbool.h>
#include <stddef.h>
#include <GL/glcorearb.h>
#include "gl_functions.h"

#define X(type, name, required) extern type bl_##name;
BL_GL_FUNCTIONS(X)
#undef X

typedef void *(*bl_gl_getproc)(const char *name);

/* Loads every function; false (with the first missing name in err) if a required one is absent. */
bool bl_gl_load(bl_gl_getproc getproc, char *err, size_t errlen);

/* The blend state a pass drew with, as the step-through records it (DESIGN section 4). */
typedef struct bl_blend_state {
    bool enabled;
    GLenum equation, src, dst;                   /* colour (RGB) */
    GLenum equation_alpha, src_alpha, dst_alpha; /* alpha, as glBlendFuncSeparate set it */
    float constant[4];
} bl_blend_state;

/* A pass's colour blend replaced, for a learner to try another (--blend, the page's and the panel's
 * blend fields): every draw of the pass blends with this equation and these factors; its alpha
 * blend stays the pass's own. */
typedef struct bl_blend_override {
    bool on;
    GLenum equation, src, dst;
} bl_blend_override;

/* Step-through capture. While capturing, blend calls are tracked and every draw records the blend
 * state it used; with suppress_blend, GL_BLEND is never really enabled (a pass's "term" image is
 * its fragments alone). Between begin and end the sample uses plain GL as usual. The pass's colour
 * blend is replaced by override (NULL or off: the pass's own); each draw records, and draws with,
 * the replaced state. */
void bl_gl_capture_begin_with(bool suppress_blend, const bl_blend_override *override);
/* While capturing, until turned off: the step-through's stencil counts the pass's fragments. Each
 * draw tests the stencil with func against ref and adds one where a fragment passes the depth test,
 * in place of the pass's own stencil state (put back after the draw); a draw that writes no colour
 * counts nothing, since it blends nothing. */
void bl_gl_capture_count_fragments(bool counting, GLenum func, GLint ref);
/* Returns the number of distinct blend states the pass's draws used (0: it drew nothing). */
int bl_gl_capture_end(bl_blend_state *state);

/* What apitrace and RenderDoc show of a frame (KHR_debug, where the GL has it; else nothing): a
 * debug group around each pass, named as the pass; a name for each program, texture and framebuffer
 * (kind: GL_PROGRAM, GL_TEXTURE, GL_FRAMEBUFFER). A captured frame reads like the step-through. */
void bl_gl_group_push(const char *name);
void bl_gl_group_pop(void);
void bl_gl_label(GLenum kind, GLuint object, const char *label);

const char *bl_gl_enum_name(GLenum e); /* blend factor/equation name, lower case, no GL_ prefix */
/* GL's own lists (GL 3.3, section 4.1.8): the blend equations and the blend factors. */
extern const GLenum bl_gl_blend_equations[5];
extern const GLenum bl_gl_blend_factors[15];
/* The equation or factor of that name ("reverse_subtract", "one_minus_src_alpha") into out; false
 * for a name that is none. */
bool bl_gl_blend_equation_named(const char *name, GLenum *out);
bool bl_gl_blend_factor_named(const char *name, GLenum *out);
const char *bl_gl_error_name(GLenum e);
/* Returns false and prints "where: GL error NAME" for each pending GL error. */
bool bl_gl_check(const char *where);

#endif
