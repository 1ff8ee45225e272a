#include "shader.h"

#include <ctype.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Which file and source each program came from, for the messages of debug builds (the sources are
 * embedded strings: they live as long as the process). */
typedef struct program_source {
    GLuint program;
    const char *file, *source, *defines;
} program_source;
#ifndef NDEBUG
static program_source sources[256];
static int source_count;
#endif

static void remember_uniforms(GLuint program);
static float footprint[3]; /* bl_shader_set_footprint's */
static void give_footprint(GLuint program);

static void remember(GLuint program, const char *file, const char *source, const char *defines)
{
#ifdef NDEBUG
    (void)program, (void)file, (void)source, (void)defines;
#else
    /* The defines (a mode, sometimes a whole included source) live on the caller's stack: a copy. */
    char *copy = defines ? strdup(defines) : NULL;
    for (int i = 0; i < source_count; i++)
        if (sources[i].program == program) { /* an id given again after a glDeleteProgram */
            free((void *)sources[i].defines);
            sources[i] = (program_source){program, file, source, copy};
            return;
        }
    if (source_count < (int)(sizeof sources / sizeof sources[0]))
        sources[source_count++] = (program_source){program, file, source, copy};
    else
        free(copy);
#endif
}

#ifndef NDEBUG
static const program_source *source_of(GLuint program)
{
    for (int i = 0; i < source_count; i++)
        if (sources[i].program == program)
            return &sources[i];
    return NULL;
}
#endif

/* Rewrites driver logs ("0:12(5): error: ...", "0(12) : error ...") as "file:12: ...". */
static void print_log(const char *file, const char *stage, const char *log)
{
    const char *line = log;
    while (*line) {
        const char *end = strchr(line, '\n');
        size_t len = end ? (size_t)(end - line) : strlen(line);
        int source = 0, lineno = 0, used = 0;
        if ((sscanf(line, "%d:%d(%*d): %n", &source, &lineno, &used) == 2 ||
             sscanf(line, "%d(%d) : %n", &source, &lineno, &used) == 2) &&
            used > 0 && (size_t)used <= len)
            fprintf(stderr, "%s:%d: %s: %.*s\n", file, lineno, stage, (int)(len - (size_t)used), line + used);
        else if (len)
            fprintf(stderr, "%s: %s: %.*s\n", file, stage, (int)len, line);
        line += len + (end ? 1 : 0);
    }
}

/* The header every shader gets. GLSL 3.30 and GLSL ES 3.00 (WebGL 2) share the language the
 * samples use; ES needs precisions, and has no gl_ClipDistance: a reflection's clip plane becomes
 * a varying its fragments are discarded by (BL_CLIP_DISTANCE in the vertex shader,
 * BL_CLIP_FRAGMENT first in the fragment shader's main, BL_CLIP_VARYING where both declare it).
 * A plane of zeros clips nothing, as GL_CLIP_DISTANCE0 disabled (room.c resets it so). */
/* Every texture read of the scene is written BL_TEXTURE(sampler, coordinates), so that while a
 * frame is sampled N x N times a pixel each sample reads its textures at its own footprint, 1/N of
 * a pixel across: an LOD bias of -log2 N (and not the pixel's mip level, which would blur every
 * minified texture once more than the box filter does). Natively the bias is each texture's and
 * sampler's GL_TEXTURE_LOD_BIAS (texture.c), and BL_TEXTURE is texture() as written: an explicit
 * bias argument, even of 0, moves llvmpipe's anisotropic filter off its own path. WebGL 2 has no
 * such parameter, so there BL_TEXTURE passes the frame's bias, bl_lod_bias, in the call. */
/* The two dialects, each a version line, its macros and its fragment head; the build's own is
 * DIALECT (a native build writes the web's too, for the reference compiler: BL_SHADER_DUMP). */
typedef struct dialect_heads {
    const char *version, *macros, *fragment_head;
} dialect_heads;
static const dialect_heads dialects[2] = {
    {"#version 330 core\n",
     "#define BL_CLIP_VARYING\n#define BL_CLIP_DISTANCE(d) gl_ClipDistance[0] = (d)\n#define BL_CLIP_FRAGMENT()\n",
     "#define BL_JITTERED(clip) (clip)\n#define BL_TEXTURE(s, p) texture(s, p)\n"},
    {"#version 300 es\n",
     "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\nprecision highp sampler3D;\n"
     "precision highp sampler2DArray;\n"
     "#ifdef VERTEX_SHADER\n#define BL_CLIP_VARYING out float bl_clip_distance;\n"
     "#define BL_CLIP_DISTANCE(d) bl_clip_distance = (d)\n"
     "#else\n#define BL_CLIP_VARYING in float bl_clip_distance;\n"
     "#define BL_CLIP_FRAGMENT() if (bl_clip_distance < 0.0) discard\n#endif\n",
     "#define BL_JITTERED(clip) (clip)\nuniform float bl_lod_bias;\n"
     "#define BL_TEXTURE(s, p) texture(s, p, bl_lod_bias)\n"},
};
#ifdef __EMSCRIPTEN__
#define DIALECT 1
#else
#define DIALECT 0
#endif

/* Every vertex shader writes its position as gl_Position = BL_JITTERED(clip): moved by bl_jitter, a
 * clip-space offset per unit of w, zero but while a supersampled frame accumulates its jittered
 * samples (bl_shader_set_footprint). So a frame can be sampled anywhere inside its pixels, and the
 * shader says so where it writes its position (shaders.jittered holds every one to it). A varying
 * that is itself a screen position (01's projective lookup of its reflection) moves with it the
 * same way. */
static const char jitter_head[] = "uniform vec2 bl_jitter;\n#define BL_JITTERED(clip) ((clip) + vec4(bl_jitter * "
                                  "(clip).w, 0.0, 0.0))\n";
/* A shader's source as the loader gives it to GL: the dialect's head, the stage, the jitter (vertex)
 * or the texture reads (fragment), the caller's defines, then the file from its line 1. */
static void assemble(int dialect, GLenum type, const char *source, const char *defines, const char *parts[7])
{
    bool vertex = type == GL_VERTEX_SHADER;
    const dialect_heads *d = &dialects[dialect];
    parts[0] = d->version;
    parts[1] = vertex ? "#define VERTEX_SHADER\n" : "#define FRAGMENT_SHADER\n";
    parts[2] = d->macros;
    parts[3] = vertex ? jitter_head : d->fragment_head;
    parts[4] = defines ? defines : "";
    parts[5] = "\n#line 1\n";
    parts[6] = source;
}

/* BL_SHADER_DUMP=DIR (natively; tests/tools/glslang_test.py): each shader the run compiles written to
 * DIR as the loader assembles it, in both dialects, for Khronos' reference compiler:
 * NNNN_FILE.vert and .frag (GLSL 3.30), NNNN_FILE.es.vert and .es.frag (GLSL ES 3.00, WebGL 2's). */
static void dump(const char *file, GLenum type, const char *source, const char *defines)
{
#ifndef __EMSCRIPTEN__
    static int count;
    const char *dir = getenv("BL_SHADER_DUMP");
    if (!dir || !*dir)
        return;
    int number = type == GL_VERTEX_SHADER ? ++count : count; /* a program's two stages share it */
    for (int dialect = 0; dialect < 2; dialect++) {
        char path[1024], name[256];
        snprintf(name, sizeof name, "%s", file);
        for (char *c = name; *c; c++)
            *c = *c == '/' || *c == '.' ? '_' : *c;
        snprintf(path, sizeof path, "%s/%04d_%s%s.%s", dir, number, name, dialect ? ".es" : "",
                 type == GL_VERTEX_SHADER ? "vert" : "frag");
        FILE *f = fopen(path, "w");
        const char *parts[7];
        assemble(dialect, type, source, defines, parts);
        for (int k = 0; f && k < 7; k++)
            fputs(parts[k], f);
        if (f)
            fclose(f);
    }
#else
    (void)file, (void)type, (void)source, (void)defines;
#endif
}

static GLuint compile(const char *file, GLenum type, const char *source, const char *defines)
{
    const char *stage = type == GL_VERTEX_SHADER ? "vertex" : "fragment";
    const char *parts[7];
    assemble(DIALECT, type, source, defines, parts);
    dump(file, type, source, defines);
    GLuint shader = glCreateShader(type);
    glShaderSource(shader, 7, parts, NULL);
    glCompileShader(shader);
    GLint ok = 0, len = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
        char *log = calloc((size_t)len + 1, 1);
        if (log) {
            glGetShaderInfoLog(shader, len, NULL, log);
            print_log(file, stage, log);
            free(log);
        }
        glDeleteShader(shader);
        return 0;
    }
    return shader;
}

GLuint bl_program(const char *file, const char *source, const char *defines)
{
    GLuint vs = compile(file, GL_VERTEX_SHADER, source, defines);
    GLuint fs = vs ? compile(file, GL_FRAGMENT_SHADER, source, defines) : 0;
    if (!fs) {
        if (vs)
            glDeleteShader(vs);
        return 0;
    }
    GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    /* Attribute slots shared by every mesh (mesh.h). */
    glBindAttribLocation(program, 0, "a_position");
    glBindAttribLocation(program, 1, "a_normal");
    glBindAttribLocation(program, 2, "a_tangent");
    glBindAttribLocation(program, 3, "a_texcoord");
    glBindAttribLocation(program, 4, "a_color");
    glLinkProgram(program);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0, len = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &len);
        char *log = calloc((size_t)len + 1, 1);
        if (log) {
            glGetProgramInfoLog(program, len, NULL, log);
            print_log(file, "link", log);
            free(log);
        }
        glDeleteProgram(program);
        return 0;
    }
    remember(program, file, source, defines);
    remember_uniforms(program);
    bl_gl_label(GL_PROGRAM, program, file);                            /* as apitrace and RenderDoc list it */
    if (footprint[0] != 0 || footprint[1] != 0 || footprint[2] != 0) { /* made while a frame is sampled */
        GLint current = 0;
        glGetIntegerv(GL_CURRENT_PROGRAM, &current);
        give_footprint(program);
        glUseProgram((GLuint)current);
    }
    return program;
}

GLuint bl_program_of_mode(const char *file, const char *source, const char *const *names, int count, int mode,
                          const char *defines)
{
    size_t size = 32 + (defines ? strlen(defines) : 0);
    for (int k = 0; k < count; k++)
        size += 32 + strlen(names[k]);
    char *text = malloc(size);
    if (!text)
        return 0;
    size_t at = 0;
    for (int k = 0; k < count; k++)
        at += (size_t)snprintf(text + at, size - at, "#define MODE_%s %d\n", names[k], k);
    snprintf(text + at, size - at, "#define MODE %d\n%s", mode, defines ? defines : "");
    GLuint program = bl_program(file, source, text);
    free(text);
    if (program && mode >= 0 && mode < count) { /* "05_bumpmap/bump.glsl, mode EMBOSS" */
        char label[200];
        snprintf(label, sizeof label, "%s, mode %s", file, names[mode]);
        bl_gl_label(GL_PROGRAM, program, label);
    }
    return program;
}

bool bl_programs_by_mode(GLuint *program, int count, const char *const *names, const char *file, const char *source,
                         const char *defines)
{
    bool ok = true;
    for (int mode = 0; mode < count; mode++)
        program[mode] = 0;
    for (int mode = 0; ok && mode < count; mode++)
        ok = (program[mode] = bl_program_of_mode(file, source, names, count, mode, defines)) != 0;
    if (!ok)
        bl_programs_delete(program, count);
    return ok;
}

void bl_programs_delete(GLuint *program, int count)
{
    for (int mode = 0; mode < count; mode++) {
        if (program[mode])
            glDeleteProgram(program[mode]);
        program[mode] = 0;
    }
}

/* Debug builds: a uniform set by name that the program's source does not declare is a typo that
 * would otherwise do nothing; said once per name. (A declared uniform that a mode's program does not
 * use also has no location: that is no mistake, and says nothing.) */
#ifndef NDEBUG
static bool declares(const char *source, const char *name)
{
    size_t n = strcspn(name, "["); /* "u_surface_origin[0]": an element of the array u_surface_origin */
    char word[128];
    snprintf(word, sizeof word, "%.*s", (int)n, name);
    for (const char *p = source; source && (p = strstr(p, word)); p += n) {
        bool starts = p == source || !(isalnum((unsigned char)p[-1]) || p[-1] == '_');
        bool ends = !(isalnum((unsigned char)p[n]) || p[n] == '_');
        if (starts && ends)
            return true;
    }
    return false;
}
#endif

/* Every program's uniforms, looked up once when it is made (bl_program): a setter then finds a
 * location by name in this table, with no call into GL (a WebGL call goes through JavaScript). An
 * array's elements are there too, "u_x[0]" as "u_x". */
typedef struct uniform_entry {
    unsigned hash;
    GLint location;
    char name[96];
} uniform_entry;
typedef struct program_uniforms {
    GLuint program;
    int count;
    uniform_entry *entries;
} program_uniforms;
static program_uniforms tables[256];
static int table_count;

static unsigned name_hash(const char *s)
{
    unsigned h = 2166136261u; /* FNV-1a */
    for (; *s; s++)
        h = (h ^ (unsigned char)*s) * 16777619u;
    return h;
}

static program_uniforms *table_of(GLuint program)
{
    static int last; /* a draw sets several uniforms of one program in a row */
    if (last < table_count && tables[last].program == program)
        return &tables[last];
    for (int i = 0; i < table_count; i++)
        if (tables[i].program == program)
            return &tables[last = i];
    return NULL;
}

static void add_entry(program_uniforms *t, int *capacity, const char *name, GLint location)
{
    if (t->count == *capacity) {
        int grown = *capacity ? 2 * *capacity : 16;
        uniform_entry *e = realloc(t->entries, (size_t)grown * sizeof *e);
        if (!e)
            return; /* then looked up in GL, as for a program without a table */
        t->entries = e, *capacity = grown;
    }
    uniform_entry *e = &t->entries[t->count++];
    snprintf(e->name, sizeof e->name, "%s", name);
    e->hash = name_hash(e->name);
    e->location = location;
}

static void remember_uniforms(GLuint program)
{
    program_uniforms *t = table_of(program);
    if (!t) {
        if (table_count == (int)(sizeof tables / sizeof tables[0]))
            return; /* beyond the table: looked up in GL on every set */
        t = &tables[table_count++];
    }
    free(t->entries);
    *t = (program_uniforms){.program = program};
    int capacity = 0;
    GLint active = 0;
    glGetProgramiv(program, GL_ACTIVE_UNIFORMS, &active);
    for (GLint i = 0; i < active; i++) {
        char name[64];
        GLint size = 0;
        GLenum type = 0;
        glGetActiveUniform(program, (GLuint)i, sizeof name, NULL, &size, &type, name);
        char *bracket = strchr(name, '[');
        if (bracket) { /* an array: each element by its index, the first also by the bare name */
            *bracket = '\0';
            for (GLint k = 0; k < size; k++) {
                char element[80];
                snprintf(element, sizeof element, "%s[%d]", name, (int)k);
                add_entry(t, &capacity, element, glGetUniformLocation(program, element));
            }
        }
        add_entry(t, &capacity, name, glGetUniformLocation(program, name));
    }
}

static GLint location(GLuint program, const char *name)
{
    const program_uniforms *t = table_of(program);
    GLint at = -1;
    if (t && t->entries) {
        unsigned h = name_hash(name);
        for (int i = 0; i < t->count; i++)
            if (t->entries[i].hash == h && !strcmp(t->entries[i].name, name)) {
                at = t->entries[i].location;
                break;
            }
    } else {
        at = glGetUniformLocation(program, name);
    }
#ifndef NDEBUG
    if (at < 0) {
        static char warned[32][64];
        static int count;
        const program_source *ps = source_of(program);
        bool known = ps && (declares(ps->source, name) || declares(ps->defines, name));
        for (int i = 0; i < count && !known; i++)
            known = !strcmp(warned[i], name);
        if (!known && ps) {
            fprintf(stderr, "%s: no uniform '%s' in this program (a typo?)\n", ps->file, name);
            if (count < 32)
                snprintf(warned[count++], sizeof warned[0], "%s", name);
        }
    }
#endif
    return at;
}

void bl_uniform_int(GLuint p, const char *name, int v) { glUniform1i(location(p, name), v); }
void bl_uniform_float(GLuint p, const char *name, float v) { glUniform1f(location(p, name), v); }
void bl_uniform_vec2(GLuint p, const char *name, const float *v) { glUniform2f(location(p, name), v[0], v[1]); }
void bl_uniform_vec3(GLuint p, const char *name, const float *v) { glUniform3fv(location(p, name), 1, v); }
void bl_uniform_vec4(GLuint p, const char *name, const float *v) { glUniform4fv(location(p, name), 1, v); }
void bl_uniform_mat4(GLuint p, const char *name, const float *m)
{
    glUniformMatrix4fv(location(p, name), 1, GL_FALSE, m);
}

/* The footprint every program has now (bl_shader_set_footprint), and a program made meanwhile too. */
static void give_footprint(GLuint p)
{
    GLint jitter = glGetUniformLocation(p, "bl_jitter"), bias = glGetUniformLocation(p, "bl_lod_bias");
    if (jitter >= 0 || bias >= 0)
        glUseProgram(p);
    if (jitter >= 0)
        glUniform2f(jitter, footprint[0], footprint[1]);
    if (bias >= 0)
        glUniform1f(bias, footprint[2]);
}

void bl_shader_set_footprint(float x, float y, float lod_bias)
{
    if (footprint[0] == x && footprint[1] == y && footprint[2] == lod_bias)
        return;
    footprint[0] = x, footprint[1] = y, footprint[2] = lod_bias;
    GLint current = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &current);
    for (int i = 0; i < table_count; i++) {
        GLuint p = tables[i].program;
        if (glIsProgram(p)) /* not deleted since; its locations asked anew: an id may have been given again */
            give_footprint(p);
    }
    /* The program that was current again, unless it was deleted while current: binding another
     * one let GL delete it at last (and every pass binds its own anyway). */
    glUseProgram(current && glIsProgram((GLuint)current) ? (GLuint)current : 0);
}
