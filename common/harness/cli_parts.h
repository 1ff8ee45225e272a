/* The command line's parts (cli.c: the common options and the sample's; cli_words.c: decimal
 * numbers, names, "did you mean" and --blend; cli_help.c: --help, a page's keys, an option's step
 * and text). Inside the harness alone. */
#ifndef BL_CLI_PARTS_H
#define BL_CLI_PARTS_H

#include "cli.h"

#include <stddef.h>

/* One line into err; returns BL_CLI_USAGE_ERROR. */
bl_cli_status bl_cli_fail(char *err, size_t errlen, const char *format, ...) __attribute__((format(printf, 3, 4)));
/* strtod for decimal numbers only: [+-] digits [. digits] [e [+-] digits]; for anything else
 * (hexadecimal, "inf", "nan") end is s. */
double bl_cli_decimal_strtod(const char *s, char **end);
/* The method named so (-1: none). */
int bl_cli_find_method(const bl_sample *s, const char *name);
/* "a, b or c" (and extra after them, where not NULL) into buf. */
void bl_cli_list_names(char *buf, size_t size, const char *const *names, int count, const char *extra);
/* "did you mean X? " to stand before more words, or " (did you mean X?)" to end a message; "" where
 * nothing is near. */
const char *bl_cli_did_you_mean(const char *given, const char *const *names, int count, char *buf, size_t size);
const char *bl_cli_hint_after(const char *given, const char *const *names, int count, char *buf, size_t size);
/* A --blend for a pass the frame does not draw: refused. */
bl_cli_status bl_cli_check_blend_passes(const bl_sample *s, const bl_cli *cli, char *err, size_t errlen);

#endif
