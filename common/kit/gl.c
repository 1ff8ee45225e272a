#include "gl.h"

#include <stdio.h>
#include <string.h>

#define X(type, name, required) type bl_##name;
BL_GL_FUNCTIONS(X)
#undef X

#ifndef NDEBUG
static void APIENTRY debug_message(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                   const GLchar *message, const void *user)
{
    (void)source, (void)id, (void)length, (void)user;
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION)
        return; /* chatter, not trouble */
    fprintf(stderr, "GL debug (%s): %s\n", type == GL_DEBUG_TYPE_ERROR ? "error" : "warning", message);
}
#endif

static bool has_extension(const char *name)
{
    GLint count = 0;
    bl_glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; i++) {
        const char *e = (const char *)bl_glGetStringi(GL_EXTENSIONS, (GLuint)i);
        if (e && !strcmp(e, name))
            return true;
    }
    return false;
}

void bl_gl_group_push(const char *name)
{
    if (bl_glPushDebugGroup)
        bl_glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name);
}

void bl_gl_group_pop(void)
{
    if (bl_glPopDebugGroup)
        bl_glPopDebugGroup();
}

void bl_gl_label(GLenum kind, GLuint object, const char *label)
{
    if (bl_glObjectLabel && object && label)
        bl_glObjectLabel(kind, object, -1, label);
}

bool bl_gl_load(bl_gl_getproc getproc, char *err, size_t errlen)
{
#define X(type, name, required)                                                                                        \
    bl_##name = (type)getproc(#name);                                                                                  \
    if (!bl_##name && (required)) {                                                                                    \
        snprintf(err, errlen, "the GL driver does not provide %s", #name);                                             \
        return false;                                                                                                  \
    }
    BL_GL_FUNCTIONS(X)
#undef X
    /* Debug groups and labels are KHR_debug's (core in GL 4.3): a driver may hand out a pointer
     * for any name it is asked, so they are kept only where the GL says it has them. */
    if (!has_extension("GL_KHR_debug"))
        bl_glPushDebugGroup = NULL, bl_glPopDebugGroup = NULL, bl_glObjectLabel = NULL;
#ifndef NDEBUG
    /* Debug builds: the driver's own messages (KHR_debug) to stderr, where it has them. Errors are
     * caught anyway: bl_gl_check after every frame fails the run on any GL error. */
    if (bl_glDebugMessageCallback) {
        bl_glEnable(GL_DEBUG_OUTPUT);
        bl_glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        bl_glDebugMessageCallback(debug_message, NULL);
    }
#endif
    return true;
}

/* ---- step-through capture: wrappers installed over the loader's pointers ---- */

static struct {
    bool active, suppress;
    bool counting;     /* the step-through's stencil counts the pass's fragments */
    GLenum count_func; /* ... testing each with this function, against count_ref */
    GLint count_ref;
    bool blend_enabled; /* as the pass asked for it, whatever was suppressed */
    bl_blend_override override;
    int states;
    bl_blend_state first;
    PFNGLENABLEPROC enable;
    PFNGLDISABLEPROC disable;
    PFNGLISENABLEDPROC is_enabled;
    PFNGLDRAWARRAYSPROC draw_arrays;
    PFNGLDRAWELEMENTSPROC draw_elements;
} capture;

static bl_blend_state current_blend(void)
{
    bl_blend_state s = {.enabled = capture.blend_enabled};
    GLint v;
    bl_glGetIntegerv(GL_BLEND_EQUATION_RGB, &v);
    s.equation = (GLenum)v;
    bl_glGetIntegerv(GL_BLEND_SRC_RGB, &v);
    s.src = (GLenum)v;
    bl_glGetIntegerv(GL_BLEND_DST_RGB, &v);
    s.dst = (GLenum)v;
    bl_glGetIntegerv(GL_BLEND_EQUATION_ALPHA, &v);
    s.equation_alpha = (GLenum)v;
    bl_glGetIntegerv(GL_BLEND_SRC_ALPHA, &v);
    s.src_alpha = (GLenum)v;
    bl_glGetIntegerv(GL_BLEND_DST_ALPHA, &v);
    s.dst_alpha = (GLenum)v;
    bl_glGetFloatv(GL_BLEND_COLOR, s.constant);
    return s;
}

static bool same_blend(const bl_blend_state *a, const bl_blend_state *b)
{
    if (a->enabled != b->enabled)
        return false;
    if (!a->enabled)
        return true;
    return a->equation == b->equation && a->src == b->src && a->dst == b->dst &&
           a->equation_alpha == b->equation_alpha && a->src_alpha == b->src_alpha && a->dst_alpha == b->dst_alpha &&
           memcmp(a->constant, b->constant, sizeof a->constant) == 0;
}

static void record_draw(void)
{
    bl_blend_state s = current_blend();
    if (capture.states == 0)
        capture.first = s;
    else if (capture.states == 1 && !same_blend(&s, &capture.first))
        capture.states = 2;
    if (capture.states == 0)
        capture.states = 1;
}

static void APIENTRY capture_enable(GLenum cap)
{
    if (cap == GL_BLEND) {
        capture.blend_enabled = true;
        if (capture.suppress)
            return;
    }
    capture.enable(cap);
}

static void APIENTRY capture_disable(GLenum cap)
{
    if (cap == GL_BLEND)
        capture.blend_enabled = false;
    capture.disable(cap);
}

static GLboolean APIENTRY capture_is_enabled(GLenum cap)
{
    if (cap == GL_BLEND)
        return capture.blend_enabled ? GL_TRUE : GL_FALSE;
    return capture.is_enabled(cap);
}

/* Before a draw with an override: blending on (unless suppressed) with the override's colour
 * equation and factors, the pass's alpha ones kept; the pass's state comes back after the draw. */
static bl_blend_state override_begin(void)
{
    bl_blend_state own = current_blend();
    const bl_blend_override *o = &capture.override;
    if (!capture.suppress)
        capture.enable(GL_BLEND);
    capture.blend_enabled = true;
    bl_glBlendEquationSeparate(o->equation, own.equation_alpha);
    bl_glBlendFuncSeparate(o->src, o->dst, own.src_alpha, own.dst_alpha);
    return own;
}

static void override_end(const bl_blend_state *own)
{
    capture.blend_enabled = own->enabled;
    if (!own->enabled)
        capture.disable(GL_BLEND);
    bl_glBlendEquationSeparate(own->equation, own->equation_alpha);
    bl_glBlendFuncSeparate(own->src, own->dst, own->src_alpha, own->dst_alpha);
}

/* The stencil state a draw leaves to the one after it. */
typedef struct stencil_state {
    GLboolean enabled;
    GLint func, ref, value_mask, fail, depth_fail, depth_pass, write_mask;
} stencil_state;

static stencil_state stencil_now(void)
{
    stencil_state s = {.enabled = capture.is_enabled(GL_STENCIL_TEST)};
    glGetIntegerv(GL_STENCIL_FUNC, &s.func);
    glGetIntegerv(GL_STENCIL_REF, &s.ref);
    glGetIntegerv(GL_STENCIL_VALUE_MASK, &s.value_mask);
    glGetIntegerv(GL_STENCIL_FAIL, &s.fail);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &s.depth_fail);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_PASS, &s.depth_pass);
    glGetIntegerv(GL_STENCIL_WRITEMASK, &s.write_mask);
    return s;
}

static void stencil_set(const stencil_state *s)
{
    (s->enabled ? capture.enable : capture.disable)(GL_STENCIL_TEST);
    glStencilFunc((GLenum)s->func, s->ref, (GLuint)s->value_mask);
    glStencilOp((GLenum)s->fail, (GLenum)s->depth_fail, (GLenum)s->depth_pass);
    glStencilMask((GLuint)s->write_mask);
}

/* While counting, each draw tests and counts with the step-through's stencil, whatever the pass set
 * (at a pixel the pass drew, a stencil test of its own passed every fragment, since a pass that
 * tests the stencil writes none); a draw with every colour channel masked (a depth-only aperture)
 * blends nothing, so its fragments are not counted. Returns the pass's own, to put back. */
static stencil_state counting_begin(void)
{
    stencil_state own = stencil_now();
    GLboolean colour[4] = {GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE};
    glGetBooleanv(GL_COLOR_WRITEMASK, colour);
    bool blends = colour[0] || colour[1] || colour[2] || colour[3];
    stencil_state count = {.enabled = GL_TRUE,
                           .func = (GLint)capture.count_func,
                           .ref = capture.count_ref,
                           .value_mask = 0xFF,
                           .fail = GL_KEEP,
                           .depth_fail = GL_KEEP,
                           .depth_pass = GL_INCR,
                           .write_mask = blends ? 0xFF : 0};
    stencil_set(&count);
    return own;
}

static void APIENTRY capture_draw_arrays(GLenum mode, GLint first, GLsizei count)
{
    bl_blend_state own = capture.override.on ? override_begin() : (bl_blend_state){0};
    stencil_state own_stencil = {0};
    if (capture.counting)
        own_stencil = counting_begin();
    record_draw();
    capture.draw_arrays(mode, first, count);
    if (capture.counting)
        stencil_set(&own_stencil);
    if (capture.override.on)
        override_end(&own);
}

static void APIENTRY capture_draw_elements(GLenum mode, GLsizei count, GLenum type, const void *idx)
{
    bl_blend_state own = capture.override.on ? override_begin() : (bl_blend_state){0};
    stencil_state own_stencil = {0};
    if (capture.counting)
        own_stencil = counting_begin();
    record_draw();
    capture.draw_elements(mode, count, type, idx);
    if (capture.counting)
        stencil_set(&own_stencil);
    if (capture.override.on)
        override_end(&own);
}

void bl_gl_capture_count_fragments(bool counting, GLenum func, GLint ref)
{
    capture.counting = counting;
    capture.count_func = func;
    capture.count_ref = ref;
}

void bl_gl_capture_begin_with(bool suppress_blend, const bl_blend_override *override)
{
    capture.active = true;
    capture.override = override && override->on ? *override : (bl_blend_override){0};
    capture.suppress = suppress_blend;
    capture.states = 0;
    /* A pass that draws nothing (a blit, a clear) reports replace, not the last pass's blend. */
    capture.first = (bl_blend_state){.enabled = false,
                                     .equation = GL_FUNC_ADD,
                                     .src = GL_ONE,
                                     .dst = GL_ZERO,
                                     .equation_alpha = GL_FUNC_ADD,
                                     .src_alpha = GL_ONE,
                                     .dst_alpha = GL_ZERO};
    capture.blend_enabled = bl_glIsEnabled(GL_BLEND);
    if (suppress_blend)
        bl_glDisable(GL_BLEND);
    capture.enable = bl_glEnable;
    capture.disable = bl_glDisable;
    capture.is_enabled = bl_glIsEnabled;
    capture.draw_arrays = bl_glDrawArrays;
    capture.draw_elements = bl_glDrawElements;
    bl_glEnable = capture_enable;
    bl_glDisable = capture_disable;
    bl_glIsEnabled = capture_is_enabled;
    bl_glDrawArrays = capture_draw_arrays;
    bl_glDrawElements = capture_draw_elements;
}

int bl_gl_capture_end(bl_blend_state *state)
{
    if (!capture.active)
        return 0;
    bl_glEnable = capture.enable;
    bl_glDisable = capture.disable;
    bl_glIsEnabled = capture.is_enabled;
    bl_glDrawArrays = capture.draw_arrays;
    bl_glDrawElements = capture.draw_elements;
    capture.active = false;
    if (capture.suppress && capture.blend_enabled)
        bl_glEnable(GL_BLEND); /* leave GL as the pass meant it */
    if (state)
        *state = capture.first;
    return capture.states;
}

const char *bl_gl_enum_name(GLenum e)
{
    switch (e) {
    case GL_ZERO: return "zero";
    case GL_ONE: return "one";
    case GL_SRC_COLOR: return "src_color";
    case GL_ONE_MINUS_SRC_COLOR: return "one_minus_src_color";
    case GL_DST_COLOR: return "dst_color";
    case GL_ONE_MINUS_DST_COLOR: return "one_minus_dst_color";
    case GL_SRC_ALPHA: return "src_alpha";
    case GL_ONE_MINUS_SRC_ALPHA: return "one_minus_src_alpha";
    case GL_DST_ALPHA: return "dst_alpha";
    case GL_ONE_MINUS_DST_ALPHA: return "one_minus_dst_alpha";
    case GL_CONSTANT_COLOR: return "constant_color";
    case GL_ONE_MINUS_CONSTANT_COLOR: return "one_minus_constant_color";
    case GL_CONSTANT_ALPHA: return "constant_alpha";
    case GL_ONE_MINUS_CONSTANT_ALPHA: return "one_minus_constant_alpha";
    case GL_SRC_ALPHA_SATURATE: return "src_alpha_saturate";
    case GL_FUNC_ADD: return "add";
    case GL_FUNC_SUBTRACT: return "subtract";
    case GL_FUNC_REVERSE_SUBTRACT: return "reverse_subtract";
    case GL_MIN: return "min";
    case GL_MAX: return "max";
    default: return "unknown";
    }
}

const GLenum bl_gl_blend_equations[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
const GLenum bl_gl_blend_factors[15] = {GL_ZERO,
                                        GL_ONE,
                                        GL_SRC_COLOR,
                                        GL_ONE_MINUS_SRC_COLOR,
                                        GL_DST_COLOR,
                                        GL_ONE_MINUS_DST_COLOR,
                                        GL_SRC_ALPHA,
                                        GL_ONE_MINUS_SRC_ALPHA,
                                        GL_DST_ALPHA,
                                        GL_ONE_MINUS_DST_ALPHA,
                                        GL_CONSTANT_COLOR,
                                        GL_ONE_MINUS_CONSTANT_COLOR,
                                        GL_CONSTANT_ALPHA,
                                        GL_ONE_MINUS_CONSTANT_ALPHA,
                                        GL_SRC_ALPHA_SATURATE};

static bool named(const char *name, const GLenum *list, int count, GLenum *out)
{
    for (int i = 0; name && i < count; i++)
        if (!strcmp(bl_gl_enum_name(list[i]), name)) {
            *out = list[i];
            return true;
        }
    return false;
}

bool bl_gl_blend_equation_named(const char *name, GLenum *out) { return named(name, bl_gl_blend_equations, 5, out); }
bool bl_gl_blend_factor_named(const char *name, GLenum *out) { return named(name, bl_gl_blend_factors, 15, out); }

const char *bl_gl_error_name(GLenum e)
{
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
    }
}

bool bl_gl_check(const char *where)
{
    bool ok = true;
    for (int i = 0; i < 16; i++) {
        GLenum e = bl_glGetError();
        if (e == GL_NO_ERROR)
            break;
        fprintf(stderr, "%s: %s\n", where, bl_gl_error_name(e));
        ok = false;
    }
    return ok;
}
