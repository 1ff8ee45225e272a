/* The input devices beyond mouse and keys, all onto one state: the BG Systems Flybox over serial
 * (--flybox DEV), the same through the built-in emulator on a pseudo-terminal (--flybox sim), and
 * a gamepad (--gamepad: sticks to x, y and twist, triggers to the levers, buttons to the bits). */
#ifndef BL_INPUT_H
#define BL_INPUT_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* A lever's rest end is pulled fully back, -1 (a gamepad's trigger released): "stop". Its
 * throttle runs from 0 there to 1 pushed fully forward. A neutral state (no device, a device lost)
 * has the stick and twist centred and both levers at rest: nothing moves. */
#define BL_LEVER_REST (-1.0f)
static inline float bl_lever_throttle(float lever) { return 0.5f * (lever - BL_LEVER_REST); }

typedef struct bl_input_state {
    bool active;    /* a device was asked for */
    bool connected; /* and answers now (otherwise the state is neutral: see BL_LEVER_REST) */
    float x, y, twist, lever1, lever2;
    uint16_t buttons;
    char warning[256]; /* why it is not connected, for the HUD */
    double poll_ms;    /* the last poll's round trip */
    unsigned long polls, dropped;
} bl_input_state;

/* What the command line asks for: --flybox DEV|sim (or NULL), --flybox-rate, --deadzone, --gamepad. */
typedef struct bl_input_config {
    const char *flybox;
    int flybox_rate;
    float deadzone;
    bool gamepad;
} bl_input_config;
/* Opens it; false with a one-line reason. */
bool bl_input_open(const bl_input_config *config, char *err, size_t errlen);
/* Once a frame. A lost Flybox leaves the state neutral with a warning (said once on stderr), and
 * is opened again every second until it answers. */
void bl_input_poll(bl_input_state *state);
void bl_input_close(void);

/* A gamepad's state (GLFW's 6 axes and 15 buttons, in GLFW's order and values) as the Flybox record
 * it stands for. */
enum {
    BL_GAMEPAD_AXIS_LEFT_X,
    BL_GAMEPAD_AXIS_LEFT_Y,
    BL_GAMEPAD_AXIS_RIGHT_X,
    BL_GAMEPAD_AXIS_RIGHT_Y,
    BL_GAMEPAD_AXIS_LEFT_TRIGGER,
    BL_GAMEPAD_AXIS_RIGHT_TRIGGER
};
enum { BL_GAMEPAD_PRESS = 1, BL_GAMEPAD_BUTTON_LAST = 14 };
struct flybox_raw;
void bl_gamepad_record(const float axes[6], const unsigned char buttons[15], struct flybox_raw *raw);

#endif
