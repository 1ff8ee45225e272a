#include "input.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#define GLFW_INCLUDE_NONE /* gl.h has the GL declarations */
#include <GLFW/glfw3.h>
#include "emulator.h"
#include "flybox.h"

static struct {
    const char *device;       /* the path opened (the emulator's, for sim) */
    char sim_path[128];
    flybox_emulator *emulator;
    flybox box;
    bool open, gamepad, glfw, warned;
    int rate;
    float deadzone;
    double retry_at;
} in;

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

bool bl_input_open(const bl_cli *cli, char *err, size_t errlen)
{
    memset(&in, 0, sizeof in);
    in.rate = cli->flybox_rate, in.deadzone = cli->deadzone, in.gamepad = cli->gamepad;
    if (cli->flybox) {
        in.device = cli->flybox;
        if (!strcmp(cli->flybox, "sim")) {
            if (!(in.emulator = flybox_emulator_start(NULL, in.sim_path, sizeof in.sim_path, err, errlen)))
                return false;
            in.device = in.sim_path;
        }
        if (!flybox_open(&in.box, in.device, in.rate, err, errlen)) {
            flybox_emulator_stop(in.emulator);
            in.emulator = NULL;
            return false;
        }
        in.open = true;
    }
    if (in.gamepad) {
        if (!glfwInit()) {
            snprintf(err, errlen, "--gamepad: GLFW cannot start (no display?)");
            return false;
        }
        in.glfw = true;
    }
    return true;
}

/* A gamepad as a Flybox record: the left stick is x and y (up positive: GLFW's y grows downwards),
 * the right stick's x the twist, the triggers (-1 released, 1 pressed) the levers, each through the
 * Flybox's 12-bit scale so that the dead zone acts the same; a value out of [-1, 1] is clamped and
 * one that is not a number (a confused driver) reads as centred. */
void bl_gamepad_record(const float axes[6], const unsigned char buttons[15], flybox_raw *raw)
{
    const float v[5] = {axes[GLFW_GAMEPAD_AXIS_LEFT_X], -axes[GLFW_GAMEPAD_AXIS_LEFT_Y],
                        axes[GLFW_GAMEPAD_AXIS_RIGHT_X], axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER],
                        axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER]};
    *raw = (flybox_raw){0};
    for (int c = 0; c < 5; c++) {
        float a = v[c] != v[c] ? 0.0f : v[c] < -1 ? -1.0f : v[c] > 1 ? 1.0f : v[c];
        raw->analog[c] = (uint16_t)lrintf(a * 2047.5f + 2047.5f);
    }
    for (int b = 0; b <= GLFW_GAMEPAD_BUTTON_LAST && b < 16; b++)
        raw->buttons |= (uint16_t)((buttons[b] == GLFW_PRESS) << b);
}

static void poll_gamepad(bl_input_state *s)
{
    GLFWgamepadstate g;
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; j++)
        if (glfwJoystickIsGamepad(j) && glfwGetGamepadState(j, &g)) {
            if (in.warned)
                fprintf(stderr, "gamepad: %s connected\n", glfwGetGamepadName(j));
            in.warned = false;
            flybox_raw raw;
            bl_gamepad_record(g.axes, g.buttons, &raw);
            flybox_state st;
            flybox_state_from_raw(&raw, in.deadzone, &st);
            s->x = st.x, s->y = st.y, s->twist = st.twist, s->lever1 = st.lever1, s->lever2 = st.lever2;
            s->buttons = st.buttons, s->connected = true;
            return;
        }
    snprintf(s->warning, sizeof s->warning, "no gamepad");
    if (!in.warned) /* once, as for a Flybox lost; GLFW reports one plugged in later */
        fprintf(stderr, "gamepad: none connected, going on with the stick centred\n");
    in.warned = true;
}

void bl_input_poll(bl_input_state *s)
{
    bool active = in.device || in.gamepad;
    *s = (bl_input_state){.active = active, .lever1 = BL_LEVER_REST, .lever2 = BL_LEVER_REST, .polls = s->polls,
                          .dropped = in.box.dropped};
    if (in.gamepad) {
        glfwPollEvents();
        poll_gamepad(s);
        return;
    }
    if (!in.device)
        return;
    char err[256];
    if (!in.open && now_s() >= in.retry_at) { /* the device came back? */
        in.retry_at = now_s() + 1;
        if (flybox_open(&in.box, in.device, in.rate, err, sizeof err)) {
            in.open = true;
            fprintf(stderr, "flybox: %s answers again\n", in.device);
        }
    }
    if (!in.open) {
        snprintf(s->warning, sizeof s->warning, "flybox: %.200s lost, retrying", in.device);
        return;
    }
    double t0 = now_s();
    flybox_raw raw;
    int r = flybox_read(&in.box, &raw, err, sizeof err);
    s->poll_ms = 1000 * (now_s() - t0);
    s->dropped = in.box.dropped;
    if (r > 0) {
        flybox_state st;
        flybox_state_from_raw(&raw, in.deadzone, &st);
        s->x = st.x, s->y = st.y, s->twist = st.twist, s->lever1 = st.lever1, s->lever2 = st.lever2;
        s->buttons = st.buttons, s->connected = true, s->polls++;
        in.warned = false;
    } else if (r < 0) {
        flybox_close(&in.box);
        in.open = false;
        in.retry_at = now_s() + 1;
        snprintf(s->warning, sizeof s->warning, "%s", err);
        if (!in.warned)
            fprintf(stderr, "%s: going on with the stick centred, retrying every second\n", err);
        in.warned = true;
    } else {
        snprintf(s->warning, sizeof s->warning, "%s", err);
    }
}

void bl_input_close(void)
{
    if (in.open)
        flybox_close(&in.box);
    flybox_emulator_stop(in.emulator);
    if (in.glfw)
        glfwTerminate();
    memset(&in, 0, sizeof in);
}
