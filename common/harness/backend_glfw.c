/* Window backend: GLFW, a 3.3 core context, mouse and keys (gamepads are read through GLFW too). */
#include "backend.h"

#include <GLFW/glfw3.h>
#include <stdio.h>
#include <dlfcn.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <unistd.h>

#include "cli.h"
#include "files.h"
#include "module.h"
#include "panel.h"

/* BL_FAULT_WINDOW="N:WxH,..." (the fault tests): before frame N the window is resized to WxH, or
 * with 0x0 minimised, and then reports a 0x0 framebuffer as it does on systems where a minimised
 * window has none (X11 keeps the size, and Xvfb has no window manager to iconify it). */
enum { FAULTS_MAX = 16 };
typedef struct window_fault {
    int frame, width, height;
} window_fault;
/* BL_KEYS="N:KEYS,..." (the tests of the window's keys): before frame N the keys KEYS are pressed,
 * one character each ('O', '+', ']', '1', ...), as if typed; '@' is F12, which has no character. */
typedef struct typed_keys {
    int frame;
    char keys[16];
} typed_keys;

static struct {
    GLFWwindow *window;
    window_fault faults[FAULTS_MAX];
    int fault_count, frame;
    typed_keys typed[FAULTS_MAX];
    int typed_count;
    int click_frame, click_x, click_y; /* BL_CLICK="N:X,Y": a Ctrl+click at window pixel X,Y before frame N */
    bool minimised;
    bl_input pending;
    bool dragging;
    double last_x, last_y;
    char description[200];
    char error[200];
    bool panel;                    /* the panel module opened over the window */
    int shown_width, shown_height; /* the frame last presented, in its own pixels */
    const char *title;
} g;

/* The X server gone (killed, a dropped ssh -X or VNC session, the window's client killed from
 * outside): Xlib calls its I/O error handler, whose default prints its own lines and calls exit().
 * Ours takes back what the run made and says what happened in one line of ours. It must not
 * return (Xlib would exit anyway), and nothing of the display may be touched again. */
static int on_display_lost(void *display)
{
    (void)display;
    bl_file_cleanup_run();
    fprintf(stderr, "%s: the display was lost (its X server closed the connection): the run ends, nothing written\n",
            g.title ? g.title : "bumplogo");
    fflush(stderr);
    _exit(1);
}

/* Xlib's XErrorEvent, as Xlib.h lays it out (not included: Xlib is GLFW's, not linked here). */
typedef struct x_error_event {
    int type;
    void *display;
    unsigned long resourceid, serial;
    unsigned char error_code, request_code, minor_code;
} x_error_event;

/* A protocol error no GLFW call expected (GLFW catches the ones it expects around its own calls):
 * the window destroyed from outside (xdotool windowclose, a window manager's kill) makes BadWindow
 * errors, which Xlib's default handler prints, six lines of its own, before it exits. Ours says it
 * in one line, after taking back what the run made. */
static int on_x_error(void *display, x_error_event *e)
{
    (void)display;
    static const char *const names[] = {[3] = "BadWindow", [9] = "BadDrawable", [4] = "BadPixmap", [13] = "BadGC"};
    const char *name = e->error_code < sizeof names / sizeof names[0] && names[e->error_code] ? names[e->error_code]
                                                                                              : "an X protocol error";
    bl_file_cleanup_run();
    fprintf(stderr, "%s: the window was closed from outside (%s from the X server): the run ends, nothing written\n",
            g.title ? g.title : "bumplogo", name);
    fflush(stderr);
    _exit(1);
}

/* Xlib's, where GLFW talks to an X server: linked by GLFW 3.3, loaded by GLFW 3.4 (so looked up in
 * the library already loaded, not linked here). */
static void watch_the_display(void)
{
    void *x11 = dlopen("libX11.so.6", RTLD_LAZY | RTLD_NOLOAD);
    if (!x11)
        return; /* Wayland, or no Xlib in this process */
    typedef int (*io_handler)(void *);
    typedef int (*error_handler)(void *, x_error_event *);
    io_handler (*set_io_handler)(io_handler) = NULL;
    error_handler (*set_error_handler)(error_handler) = NULL;
    *(void **)&set_io_handler = dlsym(x11, "XSetIOErrorHandler");
    *(void **)&set_error_handler = dlsym(x11, "XSetErrorHandler");
    if (set_io_handler)
        set_io_handler(on_display_lost);
    if (set_error_handler)
        set_error_handler(on_x_error);
    dlclose(x11); /* GLFW keeps it loaded */
}

/* The panel's module (lib/libbl_panel.so, panel_imgui.cpp): its functions, looked up by name. */
BL_MODULE(panel, BL_PANEL_FUNCTIONS, "lib/libbl_panel.so", NULL, "panel");

/* While the panel has the mouse or the keys (a field being edited), the window's own wait. */
static bool panel_has_mouse(void) { return g.panel && panel.bl_panel_wants_mouse(); }
static bool panel_has_keys(void) { return g.panel && panel.bl_panel_wants_keys(); }

static void on_error(int code, const char *message)
{
    snprintf(g.error, sizeof g.error, "%s (GLFW error 0x%x)", message, code);
}

static void queue_key(int key)
{
    if (g.pending.key_count < BL_KEY_MAX_QUEUED)
        g.pending.keys[g.pending.key_count++] = key;
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    (void)w, (void)scancode, (void)mods;
    if ((action != GLFW_PRESS && action != GLFW_REPEAT) || panel_has_keys())
        return;
    if (key == GLFW_KEY_ESCAPE)
        queue_key(BL_KEY_ESCAPE);
    else if (key == GLFW_KEY_F12)
        queue_key(BL_KEY_F12);
    else if (key == GLFW_KEY_KP_ADD || key == GLFW_KEY_EQUAL)
        queue_key('+');
    else if (key == GLFW_KEY_KP_SUBTRACT || key == GLFW_KEY_MINUS)
        queue_key('-');
    else if (key == GLFW_KEY_PAGE_UP || key == GLFW_KEY_LEFT_BRACKET)
        queue_key('['); /* the previous pass */
    else if (key == GLFW_KEY_PAGE_DOWN || key == GLFW_KEY_RIGHT_BRACKET)
        queue_key(']'); /* the next pass */
    else if (key >= 32 && key < 128)
        queue_key(key); /* GLFW's printable key codes are upper-case ASCII */
}

static void on_cursor(GLFWwindow *w, double x, double y)
{
    (void)w;
    if (g.dragging && !panel_has_mouse()) {
        g.pending.drag_dx += x - g.last_x;
        g.pending.drag_dy += y - g.last_y;
    }
    g.last_x = x, g.last_y = y;
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    (void)w;
    if (action == GLFW_PRESS && panel_has_mouse())
        return; /* a click on the panel */
    if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS && (mods & GLFW_MOD_CONTROL)) {
        g.pending.pick = true; /* Ctrl+click: a pixel's history, not a drag */
        glfwGetCursorPos(g.window, &g.pending.pick_x, &g.pending.pick_y);
    } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
        g.dragging = action == GLFW_PRESS;
    }
}

static void on_scroll(GLFWwindow *w, double dx, double dy)
{
    (void)w, (void)dx;
    if (!panel_has_mouse())
        g.pending.scroll += dy;
}

/* A whole number in 0..most at p, digits only (sscanf's %d past int is undefined); its end in *end. */
static bool whole_number(const char *p, long most, int *out, const char **end)
{
    long v = 0;
    const char *q = p;
    for (; *q >= '0' && *q <= '9'; q++)
        if ((v = 10 * v + (*q - '0')) > most)
            return false;
    *out = (int)v, *end = q;
    return q > p;
}

static bool parse_faults(const char *text, char *err, size_t errlen)
{
    for (const char *p = text; *p;) {
        window_fault f;
        int used = 0;
        const char *q = p;
        bool ok = g.fault_count < FAULTS_MAX && whole_number(q, BL_FRAMES_MAX, &f.frame, &q) && *q++ == ':' &&
                  whole_number(q, 16384, &f.width, &q) && *q++ == 'x' && whole_number(q, 16384, &f.height, &q);
        used = (int)(q - p);
        if (!ok || f.width < 0 || f.height < 0 || f.width > 16384 || f.height > 16384 ||
            (f.width == 0) != (f.height == 0) || (p[used] && p[used] != ',')) {
            snprintf(err, errlen, "BL_FAULT_WINDOW: expected N:WxH[,N:WxH...] (at most %d), got '%s'", FAULTS_MAX,
                     text);
            return false;
        }
        g.faults[g.fault_count++] = f;
        p += used + (p[used] == ',');
    }
    return true;
}

static bool parse_typed_keys(const char *text, char *err, size_t errlen)
{
    for (const char *p = text; *p;) {
        typed_keys t = {0};
        int used = 0;
        const char *q = p;
        bool ok = g.typed_count < FAULTS_MAX && whole_number(q, BL_FRAMES_MAX, &t.frame, &q) && *q++ == ':' &&
                  sscanf(q, "%15[^,]%n", t.keys, &used) == 1;
        used += (int)(q - p);
        if (!ok || (p[used] && p[used] != ',')) {
            snprintf(err, errlen, "BL_KEYS: expected N:KEYS[,N:KEYS...] (at most %d), got '%s'", FAULTS_MAX, text);
            return false;
        }
        g.typed[g.typed_count++] = t;
        p += used + (p[used] == ',');
    }
    return true;
}

static void apply_faults(void)
{
    if (g.click_frame == g.frame && g.click_x >= 0) {
        g.pending.pick = true; /* where the cursor would be */
        g.pending.pick_x = g.click_x, g.pending.pick_y = g.click_y;
    }
    for (int i = 0; i < g.typed_count; i++)
        for (const char *k = g.typed[i].keys; g.typed[i].frame == g.frame && *k; k++)
            queue_key(*k == '@' ? BL_KEY_F12 : *k);
    for (int i = 0; i < g.fault_count; i++) {
        const window_fault *f = &g.faults[i];
        if (f->frame != g.frame)
            continue;
        g.minimised = f->width == 0;
        if (g.minimised) {
            glfwIconifyWindow(g.window);
        } else {
            glfwRestoreWindow(g.window);
            glfwSetWindowSize(g.window, f->width, f->height);
        }
    }
    g.frame++;
}

static void framebuffer_size(int *width, int *height)
{
    if (g.minimised)
        *width = *height = 0;
    else
        glfwGetFramebufferSize(g.window, width, height);
}

/* The panel over the window, its callbacks chained to the window's own; without its module, one
 * line says so and the HUD's text stays (every key works either way). */
static void open_panel(void)
{
    static const char *equations[5], *factors[15];
    for (int k = 0; k < 5; k++)
        equations[k] = bl_gl_enum_name(bl_gl_blend_equations[k]);
    for (int k = 0; k < 15; k++)
        factors[k] = bl_gl_enum_name(bl_gl_blend_factors[k]);
    static const bl_panel_calls calls = {.view = bl_controls_view,
                                         .request_method = bl_controls_request_method,
                                         .request_pass = bl_controls_request_pass,
                                         .request_option = bl_controls_request_option,
                                         .request_key = bl_controls_request_key,
                                         .option_step = bl_option_step_size,
                                         .request_samples = bl_controls_request_samples,
                                         .request_blend = bl_controls_request_blend,
                                         .blend_equations = equations,
                                         .blend_factors = factors,
                                         .blend_equation_count = 5,
                                         .blend_factor_count = 15};
    char err[700];
    g.panel = bl_module_load(&panel_module, err, sizeof err) && panel.bl_panel_open(g.window, &calls, err, sizeof err);
    if (!g.panel)
        fprintf(stderr, "glfw: no panel (the HUD's text instead): %s\n", err);
}

static bool glfw_panel(void) { return g.panel && panel.bl_panel_draw(); }

/* The test hooks (BL_FAULT_WINDOW, BL_KEYS, BL_CLICK), parsed and checked against the window. */
static bool glfw_check(int width, int height, char *err, size_t errlen)
{
    const char *faults = getenv("BL_FAULT_WINDOW"), *typed = getenv("BL_KEYS"), *click = getenv("BL_CLICK");
    g.fault_count = g.typed_count = 0, g.frame = 0, g.minimised = false, g.click_frame = -1, g.click_x = -1;
    if ((faults && !parse_faults(faults, err, errlen)) || (typed && !parse_typed_keys(typed, err, errlen)))
        return false;
    if (click) { /* N:X,Y, whole numbers, the pixel inside the window */
        char *end = NULL;
        const char *p = click;
        long v[3] = {-1, -1, -1};
        for (int k = 0; k < 3; k++) {
            errno = 0;
            v[k] = *p >= '0' && *p <= '9' ? strtol(p, &end, 10) : -1;
            if (v[k] < 0 || errno || *end != (k == 0 ? ':' : k == 1 ? ',' : '\0')) {
                v[k] = -1;
                break;
            }
            p = end + 1;
        }
        if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] > 1000000 || v[1] >= width || v[2] >= height) {
            snprintf(err, errlen, "BL_CLICK: expected N:X,Y with the pixel inside the %dx%d window, got '%s'", width,
                     height, click);
            return false;
        }
        g.click_frame = (int)v[0], g.click_x = (int)v[1], g.click_y = (int)v[2];
    }
    return true;
}

static bool glfw_open(int width, int height, const char *title, char *err, size_t errlen)
{
    g.title = title;
    glfwSetErrorCallback(on_error);
    if (!bl_glfw_init()) {
        snprintf(err, errlen, "glfw: cannot open a window: %s", g.error[0] ? g.error : "glfwInit failed");
        return false;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_DEPTH_BITS, 0); /* all depth lives in the offscreen target */
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    g.window = glfwCreateWindow(width, height, title, NULL, NULL);
    if (!g.window) {
        snprintf(err, errlen, "glfw: cannot create a GL 3.3 core window: %s", g.error);
        glfwTerminate();
        return false;
    }
    watch_the_display();
    glfwMakeContextCurrent(g.window);
    glfwSwapInterval(1);
    glfwSetKeyCallback(g.window, on_key);
    glfwSetCursorPosCallback(g.window, on_cursor);
    glfwSetMouseButtonCallback(g.window, on_button);
    glfwSetScrollCallback(g.window, on_scroll);
    glfwGetCursorPos(g.window, &g.last_x, &g.last_y);
    open_panel();
    return true;
}

static void *glfw_getproc(const char *name) { return (void *)glfwGetProcAddress(name); }

/* Where the frame is shown in the window: beside the panel and a pixel's history (the panel's
 * module says where), or the whole window. */
static void frame_area(int ww, int wh, float rect[4])
{
    rect[0] = rect[1] = 0, rect[2] = (float)ww, rect[3] = (float)wh;
    if (g.panel && g.shown_width > 0 && g.shown_height > 0)
        panel.bl_panel_frame_area(ww, wh, g.shown_width, g.shown_height, rect);
}

static void glfw_poll(bl_input *in)
{
    apply_faults();
    glfwPollEvents();
    *in = g.pending;
    in->close_requested = glfwWindowShouldClose(g.window);
    glfwGetCursorPos(g.window, &in->mouse_x, &in->mouse_y);
    framebuffer_size(&in->window_width, &in->window_height);
    /* The cursor and a click in the frame's own rectangle, as the run maps them to its pixels. */
    float r[4];
    frame_area(in->window_width, in->window_height, r);
    in->mouse_x -= r[0], in->mouse_y -= r[1];
    if (in->pick) {
        in->pick_x -= r[0], in->pick_y -= r[1];
        in->pick = in->pick_x >= 0 && in->pick_y >= 0 && in->pick_x < r[2] && in->pick_y < r[3];
    }
    in->window_width = (int)lroundf(r[2]), in->window_height = (int)lroundf(r[3]);
    g.pending = (bl_input){0};
}

static void glfw_present(GLuint fbo, int width, int height)
{
    int ww, wh;
    framebuffer_size(&ww, &wh);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    g.shown_width = width, g.shown_height = height;
    if (ww > 0 && wh > 0) { /* minimised: nothing to copy into */
        float r[4];         /* from the top left; GL's window origin is the bottom left */
        frame_area(ww, wh, r);
        int x0 = (int)lroundf(r[0]), x1 = (int)lroundf(r[0] + r[2]);
        int y1 = wh - (int)lroundf(r[1]), y0 = wh - (int)lroundf(r[1] + r[3]);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
        glBlitFramebuffer(0, 0, width, height, x0, y0, x1, y1, GL_COLOR_BUFFER_BIT,
                          x1 - x0 == width && y1 - y0 == height ? GL_NEAREST : GL_LINEAR);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, ww, wh);
}

static void glfw_swap(void) { glfwSwapBuffers(g.window); }

static void glfw_close(void)
{
    if (g.panel)
        panel.bl_panel_close();
    g.panel = false;
    if (g.window)
        glfwDestroyWindow(g.window);
    g.window = NULL;
    glfwTerminate();
}

static const char *glfw_describe(void)
{
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    int major, minor, revision; /* the version alone: glfwGetVersionString() lists every compile option */
    glfwGetVersion(&major, &minor, &revision);
    snprintf(g.description, sizeof g.description, "glfw %d.%d.%d (%s)", major, minor, revision,
             renderer ? renderer : "?");
    return g.description;
}

bool bl_glfw_init(void)
{
#ifdef GLFW_PLATFORM /* GLFW 3.4 and later: a platform is chosen at run time */
    /* With an X display and no Wayland one, X11 at once: GLFW 3.4 would first probe Wayland, whose
     * library prints "XDG_RUNTIME_DIR is invalid or not set" on stderr where that is unset (su, sudo,
     * xvfb-run). */
    const char *x = getenv("DISPLAY"), *wl = getenv("WAYLAND_DISPLAY");
    if (x && *x && !(wl && *wl) && glfwPlatformSupported(GLFW_PLATFORM_X11))
        glfwInitHint(GLFW_PLATFORM, GLFW_PLATFORM_X11);
#endif
    return glfwInit() == GLFW_TRUE;
}

bool bl_display_available(void)
{
    const char *x = getenv("DISPLAY"), *wl = getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wl && *wl);
}

const bl_backend bl_backend_glfw = {.name = "glfw",
                                    .has_window = true,
                                    .open = glfw_open,
                                    .check = glfw_check,
                                    .getproc = glfw_getproc,
                                    .poll = glfw_poll,
                                    .present = glfw_present,
                                    .swap = glfw_swap,
                                    .close = glfw_close,
                                    .describe = glfw_describe,
                                    .panel = glfw_panel};
