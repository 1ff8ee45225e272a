/* The command line's words (cli_parts.h): decimal numbers, methods by name, lists of names, "did
 * you mean", and --blend's PASS=EQUATION:SRC:DST. */
#include "cli_parts.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <math.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* strtod for decimal numbers only: [+-] digits [. digits] [e [+-] digits]. strtod also takes
 * hexadecimal ("0x10" is 16), "inf", "nan" and "infinity", which no option means; for those end is s. */
double bl_cli_decimal_strtod(const char *s, char **end)
{
    const char *p = s;
    p += *p == '+' || *p == '-';
    size_t digits = strspn(p, "0123456789");
    p += digits;
    if (*p == '.') {
        size_t fraction = strspn(p + 1, "0123456789");
        digits += fraction;
        p += 1 + fraction;
    }
    if (digits && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        q += *q == '+' || *q == '-';
        size_t exponent = strspn(q, "0123456789");
        if (exponent)
            p = q + exponent;
    }
    if (!digits) {
        *end = (char *)s;
        return 0;
    }
    double v = strtod(s, end);
    if (*end != p) /* strtod read another form than the one checked */
        *end = (char *)s;
    return v;
}

const char *bl_decimal_trouble(const char *s, bool as_float)
{
    char *end;
    errno = 0;
    double v = bl_cli_decimal_strtod(s, &end);
    if (end == s || *end)
        return NULL;      /* not a decimal number at all: the option's own message says what it takes */
    bool nonzero = false; /* a digit of the mantissa other than 0: the number is not zero */
    for (const char *p = s; *p && *p != 'e' && *p != 'E'; p++)
        nonzero = nonzero || (*p >= '1' && *p <= '9');
    if (errno == ERANGE && fabs(v) > 1)
        return "is too large to represent";
    if (v != 0 && fabs(v) < DBL_MIN)
        return "is subnormal (under 2.2e-308 in size): too small to compute with";
    if (v == 0 && nonzero)
        return "is too small to represent: it underflows to zero";
    if (as_float && v != 0 && fabs(v) < FLT_MIN)
        return "is too small for the float it is held in (under 1.18e-38 in size, a float is subnormal or zero)";
    return NULL;
}

bool bl_parse_decimal(const char *s, double *out)
{
    if (!*s || isspace((unsigned char)*s))
        return false;
    char *end;
    errno = 0;
    double v = bl_cli_decimal_strtod(s, &end);
    if (errno == ERANGE || *end || end == s || !isfinite(v) || bl_decimal_trouble(s, false))
        return false;
    *out = v;
    return true;
}

int bl_cli_find_method(const bl_sample *s, const char *name)
{
    for (int i = 0; i < s->method_count; i++)
        if (strcmp(s->methods[i].name, name) == 0)
            return i;
    return -2;
}

void bl_cli_list_names(char *buf, size_t size, const char *const *names, int count, const char *extra)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < count && used < size; i++)
        used += (size_t)snprintf(buf + used, size - used, "%s%s", i ? ", " : "", names[i]);
    if (extra && used < size)
        snprintf(buf + used, size - used, ", %s", extra);
}

/* The edit distance between a and b (insertions, deletions, substitutions and swaps of two
 * neighbours, each 1), or more than limit once it must be: the words are short. */
static int edit_distance(const char *a, const char *b, int limit)
{
    enum { LONGEST = 64 };
    size_t n = strlen(a), m = strlen(b);
    if (n >= LONGEST || m >= LONGEST || (n > m ? n - m : m - n) > (size_t)limit)
        return limit + 1;
    int d[LONGEST + 1][LONGEST + 1];
    for (size_t i = 0; i <= n; i++)
        d[i][0] = (int)i;
    for (size_t j = 0; j <= m; j++)
        d[0][j] = (int)j;
    for (size_t i = 1; i <= n; i++)
        for (size_t j = 1; j <= m; j++) {
            int best = d[i - 1][j - 1] + (a[i - 1] != b[j - 1]);
            best = d[i - 1][j] + 1 < best ? d[i - 1][j] + 1 : best;
            best = d[i][j - 1] + 1 < best ? d[i][j - 1] + 1 : best;
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] && d[i - 2][j - 2] + 1 < best)
                best = d[i - 2][j - 2] + 1;
            d[i][j] = best;
        }
    return d[n][m];
}

const char *bl_did_you_mean(const char *given, const char *const *names, int count, char *buf, size_t size)
{
    /* Near enough to be a slip: a third of the word's letters at most, and at least one; a word of
     * less than two letters of its own (a bare "--", "-") is too short to guess from. */
    size_t own = strlen(given) - strspn(given, "-");
    int limit = (int)strlen(given) / 3 > 1 ? (int)strlen(given) / 3 : 1, best = limit + 1;
    for (int i = 0; i < count && own >= 2; i++) {
        int d = edit_distance(given, names[i], limit);
        best = d < best ? d : best;
    }
    /* Every name as near as the nearest: "of" is as near "on" as "off", and a guess picks neither. */
    size_t at = 0;
    buf[0] = '\0';
    for (int i = 0, said = 0; i < count && best <= limit; i++)
        if (edit_distance(given, names[i], limit) == best && at < size)
            at += (size_t)snprintf(buf + at, size - at, "%s%s", said++ ? " or " : "did you mean ", names[i]);
    if (buf[0] && at < size)
        snprintf(buf + at, size - at, "?");
    return buf;
}

/* "did you mean X? ", or "" where nothing is near: to stand before more words. */
const char *bl_cli_did_you_mean(const char *given, const char *const *names, int count, char *buf, size_t size)
{
    size_t n = strlen(bl_did_you_mean(given, names, count, buf, size - 1));
    if (n)
        buf[n] = ' ', buf[n + 1] = '\0';
    return buf;
}

/* " (did you mean X?)", or "": to end a message. */
const char *bl_cli_hint_after(const char *given, const char *const *names, int count, char *buf, size_t size)
{
    char words[160];
    if (*bl_did_you_mean(given, names, count, words, sizeof words))
        snprintf(buf, size, " (%.*s)", size > 3 ? (int)size - 4 : 0, words);
    else
        buf[0] = '\0';
    return buf;
}

bl_cli_status bl_blend_parse(const bl_sample *s, const char *value, bl_blend_override blend[BL_MAX_PASSES], char *err,
                             size_t errlen)
{
    for (int k = 0; k < BL_MAX_PASSES; k++)
        blend[k] = (bl_blend_override){0};
    if (!*value)
        return bl_cli_fail(err, errlen,
                           "--blend: expected PASS=EQUATION:SRC:DST (as bump_shifted=add:one:one), got ''");
    const char *at = value;
    for (bool more = true; more;) {
        char item[160], *fields[4];
        size_t n = strcspn(at, ",");
        if (n >= sizeof item)
            return bl_cli_fail(err, errlen, "--blend: '%.40s...' is too long for PASS=EQUATION:SRC:DST", at);
        memcpy(item, at, n);
        item[n] = '\0';
        more = at[n] == ','; /* a comma promises another item: "a=..., " with nothing after is refused */
        at += n + more;
        if (!n)
            return bl_cli_fail(
                err, errlen, "--blend: an empty item in '%s' (a comma with no PASS=EQUATION:SRC:DST after it)", value);
        /* Exactly PASS=EQUATION:SRC:DST: one '=', then two ':' (a fourth field is no blend's). */
        char *eq = strchr(item, '=');
        int count = 0;
        if (eq) {
            *eq = '\0';
            fields[count++] = item;
            for (char *part = eq + 1; part && count < 5; count++) {
                char *colon = strchr(part, ':');
                if (count < 4)
                    fields[count] = part;
                if (colon)
                    *colon = '\0';
                part = colon ? colon + 1 : NULL;
            }
        }
        if (count != 4) {
            if (eq)
                *eq = '=';
            for (char *p = eq ? eq + 1 : item; eq && p < item + n; p++)
                if (!*p)
                    *p = ':';
            return bl_cli_fail(err, errlen,
                               "--blend: expected PASS=EQUATION:SRC:DST, three fields after the pass (as "
                               "bump_shifted=add:one:one), got '%s'",
                               item);
        }
        const char *names[BL_MAX_PASSES];
        int pass = -1;
        for (int k = 0; k < s->pass_count; k++) {
            names[k] = s->passes[k].name;
            if (!strcmp(names[k], fields[0]))
                pass = k;
        }
        char hint[96], list[512];
        if (pass < 0) {
            bl_cli_list_names(list, sizeof list, names, s->pass_count, NULL);
            return bl_cli_fail(err, errlen, "--blend: unknown pass '%s' (%sone of: %s)", fields[0],
                               bl_cli_did_you_mean(fields[0], names, s->pass_count, hint, sizeof hint), list);
        }
        bl_blend_override o = {.on = true};
        const char *equation_names[5], *factor_names[15];
        for (int k = 0; k < 5; k++)
            equation_names[k] = bl_gl_enum_name(bl_gl_blend_equations[k]);
        for (int k = 0; k < 15; k++)
            factor_names[k] = bl_gl_enum_name(bl_gl_blend_factors[k]);
        if (!bl_gl_blend_equation_named(fields[1], &o.equation)) {
            bl_cli_list_names(list, sizeof list, equation_names, 5, NULL);
            return bl_cli_fail(err, errlen, "--blend: unknown equation '%s' (%sone of: %s)", fields[1],
                               bl_cli_did_you_mean(fields[1], equation_names, 5, hint, sizeof hint), list);
        }
        for (int f = 2; f < 4; f++)
            if (!bl_gl_blend_factor_named(fields[f], f == 2 ? &o.src : &o.dst)) {
                bl_cli_list_names(list, sizeof list, factor_names, 15, NULL);
                return bl_cli_fail(err, errlen, "--blend: unknown factor '%s' (%sone of: %s)", fields[f],
                                   bl_cli_did_you_mean(fields[f], factor_names, 15, hint, sizeof hint), list);
            }
        if (blend[pass].on)
            return bl_cli_fail(err, errlen, "--blend: pass '%s' is given twice in '%s': give each pass once", fields[0],
                               value);
        blend[pass] = o;
    }
    return BL_CLI_RUN;
}

/* A --blend for a pass the frame does not draw would change nothing, silently: the method's passes
 * (every method's, with --method all), up to --pass, are the ones a blend can be given. */
bl_cli_status bl_cli_check_blend_passes(const bl_sample *s, const bl_cli *cli, char *err, size_t errlen)
{
    for (int pass = 0; pass < s->pass_count; pass++) {
        if (!cli->blend[pass].on)
            continue;
        const char *name = s->passes[pass].name;
        if (cli->method < 0) { /* --method all */
            bool drawn = false;
            for (int m = 0; m < s->method_count; m++)
                drawn |= !s->methods[m].passes || (s->methods[m].passes & (1u << pass));
            if (!drawn)
                return bl_cli_fail(err, errlen, "--blend: no method draws the pass '%s'", name);
            continue;
        }
        int passes[BL_MAX_PASSES], n = bl_method_passes(s, cli->method, passes), at = -1;
        const char *names[BL_MAX_PASSES];
        for (int k = 0; k < n; k++) {
            names[k] = s->passes[passes[k]].name;
            at = passes[k] == pass ? k : at;
        }
        char list[512];
        if (at < 0) {
            bl_cli_list_names(list, sizeof list, names, n, NULL);
            return bl_cli_fail(err, errlen, "--blend: the method %s draws no pass '%s' (its passes: %s)",
                               s->methods[cli->method].name, name, list);
        }
        if (cli->stop_pass >= 0 && at > cli->stop_pass) {
            bl_cli_list_names(list, sizeof list, names, cli->stop_pass + 1, NULL);
            return bl_cli_fail(err, errlen,
                               "--blend: the pass '%s' comes after --pass %d, where the frame stops (drawn: %s)", name,
                               cli->stop_pass + 1, list);
        }
    }
    return BL_CLI_RUN;
}
