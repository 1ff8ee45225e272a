// The window's panel with Dear ImGui (Debian's libimgui-dev and its GLFW and OpenGL 3 backends): a
// thin shim with panel.h's C interface. Everything it shows comes from the run's view and the
// sample's tables (bl_run_view, bl_sample); everything it changes goes through bl_panel_calls, the
// page's requests.
//
// For the tests: BL_PANEL_CLICK="N:X,Y[,N:X,Y...]" clicks the left button at window pixel X,Y at the
// panel's frame N (the cursor there from N - 1, pressed at N, released at N + 1), as a mouse would;
// BL_PANEL_ITEMS=1 prints
// each frame's widgets ("panel item: NAME X0 Y0 X1 Y1", window pixels) on stderr, so a test can find
// where to click.
#include "panel.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cfloat>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace
{

struct click {
    int frame;
    float x, y;
};

struct panel_state {
    GLFWwindow *window = nullptr;
    bl_panel_calls calls{};
    std::vector<click> clicks;
    bool print_items = false;
    int frame = 0;
    float frame_ms[120] = {}; // the last two seconds at 60 Hz, for the plot
    int frame_ms_next = 0;
    char option_text[16][96] = {}; // a field's text, per option, kept while it is edited
    bool editing[16] = {};
    bool failed = false; // an exception in a frame: the HUD's text from then on
    // What the panel and the history took of the window last frame, so the frame goes beside them
    // (the panel over 05's sphere hid what it explains): the panel's column, the history's band.
    float column = 0, band = 0;
} panel;

// The window's part the frame is shown in, at its own aspect: right of the panel's column, above
// the history's band, centred there (x, y from the top left, width, height).
void frame_rect(int ww, int wh, int fw, int fh, float rect[4])
{
    float x0 = panel.column, aw = ww - x0, ah = wh - panel.band;
    if (aw < ww / 3.0f || ah < wh / 3.0f || fw <= 0 || fh <= 0) // no room: the whole window, as without a panel
        x0 = 0, aw = (float)ww, ah = (float)wh;
    float scale = std::min(aw / fw, ah / fh);
    rect[2] = fw * scale, rect[3] = fh * scale;
    rect[0] = x0 + (aw - rect[2]) / 2, rect[1] = (ah - rect[3]) / 2;
}

void item(const char *name)
{
    if (!panel.print_items)
        return;
    ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    std::fprintf(stderr, "panel item: %s %.0f %.0f %.0f %.0f\n", name, a.x, a.y, b.x, b.y);
}

// With BL_PANEL_ITEMS, a rectangle of the window's (the panel's, the history's, the frame's) in the
// same form as an item's, for the tests to see that none covers another.
void print_rect(const char *name, float x0, float y0, float x1, float y1)
{
    if (panel.print_items)
        std::fprintf(stderr, "panel item: %s %.0f %.0f %.0f %.0f\n", name, x0, y0, x1, y1);
}

// The test's clicks, as a hand makes them: the cursor over the widget from frame N - 1 (ImGui finds
// what is hovered before the button goes down), the button down at N, up at N + 1.
void inject_clicks()
{
    ImGuiIO &io = ImGui::GetIO();
    for (const click &c : panel.clicks) {
        if (panel.frame < c.frame - 1 || panel.frame > c.frame + 1)
            continue;
        bool down = panel.frame == c.frame;
#if IMGUI_VERSION_NUM >= 18700
        io.AddMousePosEvent(c.x, c.y);
        io.AddMouseButtonEvent(0, down);
#else
        io.MousePos = ImVec2(c.x, c.y);
        io.MouseDown[0] = down;
#endif
    }
}

void request_option(const bl_option &o, const char *value)
{
    std::string text = std::string(o.name) + " " + value;
    panel.calls.request_option(text.c_str());
}

// A value typed as text, as on the command line, taken when the field is left (Enter leaves it).
// Dear ImGui's InputInt and InputFloat took a typed value with ImGuiInputTextFlags_EnterReturnsTrue,
// which 1.91 refuses there with an assertion; a text field taken on IsItemDeactivatedAfterEdit reads
// the same on 1.86 (Debian 12), 1.90 (13) and later. True with the text in text when it changed.
bool text_field(int index, const char *current, float width, char *&text)
{
    text = panel.option_text[index % 16];
    if (!panel.editing[index % 16])
        std::snprintf(text, sizeof panel.option_text[0], "%s", current);
    ImGui::SetNextItemWidth(width);
    ImGui::InputText("##value", text, sizeof panel.option_text[0]);
    panel.editing[index % 16] = ImGui::IsItemActive();
    return ImGui::IsItemDeactivatedAfterEdit() && std::strcmp(text, current) != 0;
}

// A number's field with its step buttons, - and +, square, at its right end (as InputScalar draws
// them): the typed value or one step down or up, in value; true when one was given.
bool number_field(int index, const char *current, char *value, size_t size, int &step)
{
    const ImGuiStyle &style = ImGui::GetStyle();
    float button = ImGui::GetFrameHeight(), width = ImGui::CalcItemWidth();
    float field = std::max(1.0f, width - 2 * (button + style.ItemInnerSpacing.x));
    char *text = nullptr;
    step = 0;
    ImGui::BeginGroup();
    bool typed = text_field(index, current, field, text);
    ImGui::SameLine(0, style.ItemInnerSpacing.x);
    if (ImGui::Button("-", ImVec2(button, button)))
        step = -1;
    ImGui::SameLine(0, style.ItemInnerSpacing.x);
    if (ImGui::Button("+", ImVec2(button, button)))
        step = 1;
    ImGui::EndGroup();
    if (typed)
        std::snprintf(value, size, "%s", text);
    return typed || step;
}

void option_widget(const bl_option &o, int index)
{
    ImGui::PushID(index);
    char value[96], current[96];
    int step = 0;
    switch (o.type) {
    case BL_OPTION_INT: {
        int v = *static_cast<int *>(o.value);
        std::snprintf(current, sizeof current, "%d", v);
        if (number_field(index, current, value, sizeof value, step)) {
            if (step)
                std::snprintf(value, sizeof value, "%d", v + step);
            request_option(o, value);
        }
        break;
    }
    case BL_OPTION_FLOAT: {
        float v = *static_cast<float *>(o.value);
        double size = panel.calls.option_step(&o);
        std::snprintf(current, sizeof current, "%.4g", v);
        if (number_field(index, current, value, sizeof value, step)) {
            // The step buttons land on the step's grid, as + and - do: round numbers.
            if (step)
                std::snprintf(value, sizeof value, "%.9g",
                              size *
                                  (double)(long long)((v + step * size) / size + (v + step * size < 0 ? -0.5 : 0.5)));
            request_option(o, value);
        }
        break;
    }
    case BL_OPTION_CHOICE: {
        int v = *static_cast<int *>(o.value);
        const char *shown = o.choices[v];
        if (ImGui::BeginCombo("##value", shown)) {
            for (int k = 0; o.choices[k]; k++)
                if (ImGui::Selectable(o.choices[k], k == v) && k != v)
                    request_option(o, o.choices[k]);
            ImGui::EndCombo();
        }
        break;
    }
    case BL_OPTION_FLAG: {
        bool v = *static_cast<bool *>(o.value);
        if (ImGui::Checkbox(o.name, &v))
            request_option(o, v ? "1" : "0");
        break;
    }
    case BL_OPTION_FLOATS: { // "a,b,c,d" as the command line takes it
        int n = 0;
        for (int k = 0; k < o.count && n < (int)sizeof current; k++)
            n += std::snprintf(current + n, sizeof current - n, "%s%g", k ? "," : "",
                               static_cast<const float *>(o.value)[k]);
        char *text = nullptr;
        if (text_field(index, current, ImGui::CalcItemWidth(), text))
            request_option(o, text);
        break;
    }
    case BL_OPTION_CUSTOM: // a value with its own syntax ("auto", "0.5"), as the sample writes it
        if (o.show) {
            o.show(o.value, current, sizeof current);
            char *text = nullptr;
            if (text_field(index, current, ImGui::CalcItemWidth(), text))
                request_option(o, text);
            break;
        }
        [[fallthrough]];
    default: // files, and values the sample cannot show: the command line's
        ImGui::TextDisabled("%s (on the command line only)", o.name);
        ImGui::PopID();
        return;
    }
    item(o.name); // the field and its step buttons, without the name beside them
    if (o.type != BL_OPTION_FLAG) {
        ImGui::SameLine();
        ImGui::TextUnformatted(o.name);
    }
    if (ImGui::IsItemHovered() && (o.type == BL_OPTION_INT || o.type == BL_OPTION_FLOAT))
        ImGui::SetTooltip("%s, in [%g, %g]; a typed value is taken with Enter", o.help, o.min, o.max);
    else if (ImGui::IsItemHovered() && o.help)
        ImGui::SetTooltip("%s", o.help);
    ImGui::PopID();
}

// ImGui's built-in font has Latin-1 only: the history's minus and arrow in ASCII.
std::string latin1(std::string text)
{
    for (const auto &[from, to] : {std::pair<const char *, const char *>{"\u2212", "-"}, {"\u2192", "->"}})
        for (size_t at; (at = text.find(from)) != std::string::npos;)
            text.replace(at, std::strlen(from), to);
    return text;
}

// The history's table: a row a line, tabs between its cells (step.c); a line with no tab a caption.
// Parsed when it changes (a click), not every frame it is shown.
struct history {
    std::string cells;
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> captions;
} shown_history;

void parse_history(const char *cells)
{
    if (shown_history.cells == cells)
        return;
    shown_history = history{cells, {}, {}};
    auto &rows = shown_history.rows;
    auto &captions = shown_history.captions;
    for (const char *line = cells; *line;) {
        const char *end = std::strchr(line, '\n');
        std::string text = latin1(std::string(line, end ? end - line : std::strlen(line)));
        line = end ? end + 1 : line + text.size();
        if (text.find('\t') == std::string::npos) {
            captions.push_back(text);
            continue;
        }
        std::vector<std::string> row;
        for (size_t at = 0;;) {
            size_t tab = text.find('\t', at);
            row.push_back(text.substr(at, tab == std::string::npos ? std::string::npos : tab - at));
            if (tab == std::string::npos)
                break;
            at = tab + 1;
        }
        rows.push_back(row);
    }
}

void history_table(const char *cells)
{
    parse_history(cells);
    const auto &rows = shown_history.rows;
    const auto &captions = shown_history.captions;
    if (!captions.empty())
        ImGui::TextWrapped("%s", captions.front().c_str());
    if (!rows.empty() &&
        ImGui::BeginTable("history", (int)rows.front().size(),
                          ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
        for (size_t c = 0; c < rows.front().size(); c++) // the blend's column takes what is left, wrapped
            ImGui::TableSetupColumn(rows.front()[c].c_str(), c == 3 ? ImGuiTableColumnFlags_WidthStretch : 0);
        ImGui::TableHeadersRow();
        for (size_t r = 1; r < rows.size(); r++) {
            ImGui::TableNextRow();
            for (size_t c = 0; c < rows[r].size(); c++) {
                ImGui::TableSetColumnIndex((int)c);
                if (rows[r][c] == "CLAMPED")
                    ImGui::TextColored(ImVec4(1, 0.45f, 0.35f, 1), "%s", rows[r][c].c_str());
                else if (c == 3)
                    ImGui::TextWrapped("%s", rows[r][c].c_str());
                else
                    ImGui::TextUnformatted(rows[r][c].c_str());
            }
        }
        ImGui::EndTable();
    }
    for (size_t k = 1; k < captions.size(); k++)
        ImGui::TextWrapped("%s", captions[k].c_str());
}

// A combo's width that shows the longest of its names whole.
float widest(const char *const *names, int count)
{
    float w = 0;
    for (int k = 0; k < count; k++)
        w = std::max(w, ImGui::CalcTextSize(names[k]).x);
    return w + ImGui::GetFrameHeight() + 2 * ImGui::GetStyle().FramePadding.x;
}

// The shown pass's colour blend as three combos from GL's own lists (--blend's names), any of
// them changed at once on the frame, and a button back to the technique's own.
void blend_fields(const bl_run_view &v, const char *pass)
{
    const bl_panel_calls &c = panel.calls;
    if (!c.request_blend || !v.blend_equation)
        return;
    const char *chosen[3] = {v.blend_equation, v.blend_src, v.blend_dst};
    const char *labels[3] = {"##equation", "##src", "##dst"};
    for (int f = 0; f < 3; f++) {
        const char *const *names = f == 0 ? c.blend_equations : c.blend_factors;
        int count = f == 0 ? c.blend_equation_count : c.blend_factor_count;
        ImGui::SetNextItemWidth(widest(names, count)); // every name whole ("reverse_subtract")
        if (ImGui::BeginCombo(labels[f], chosen[f])) {
            for (int k = 0; k < count; k++) {
                if (ImGui::Selectable(names[k], !std::strcmp(names[k], chosen[f])) &&
                    std::strcmp(names[k], chosen[f])) {
                    const char *now[3] = {chosen[0], chosen[1], chosen[2]};
                    now[f] = names[k];
                    char spec[200];
                    std::snprintf(spec, sizeof spec, "%s=%s:%s:%s", pass, now[0], now[1], now[2]);
                    c.request_blend(spec);
                }
                if (panel.print_items) {
                    std::string name = std::string(labels[f] + 2) + " " + names[k];
                    item(name.c_str());
                }
            }
            ImGui::EndCombo();
        }
        item(labels[f] + 2);
        ImGui::SameLine();
        ImGui::TextUnformatted(f == 0 ? "equation" : f == 1 ? "× term (src)" : "× total (dst)");
    }
    if (v.blend_changed) {
        char spec[96];
        std::snprintf(spec, sizeof spec, "%s=", pass);
        if (ImGui::Button("the technique's own blend"))
            c.request_blend(spec);
        item("own blend");
    }
}

// A clicked pixel: its history in a window of its own (a table is wider than the panel) in the
// corner away from the pixel, and the pixel marked where the window shows it.
void picked_pixel(const bl_run_view &v, int ww, int wh)
{
    panel.band = 0;
    if (v.picked) { // the history in a band of its own along the bottom, right of the panel's column
        float height = std::max(200.0f, wh * 0.38f);
        ImGui::SetNextWindowPos(ImVec2(panel.column, (float)wh - height), ImGuiCond_Always);
        ImGui::SetNextWindowSize(ImVec2((float)ww - panel.column - 8, height - 8), ImGuiCond_Always);
        ImGui::SetNextWindowBgAlpha(0.85f);
        ImGui::Begin("pixel history (Esc clears, Ctrl+click another)", nullptr,
                     ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_HorizontalScrollbar);
        history_table(v.history_table);
        ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
        print_rect("window history", at.x, at.y, at.x + size.x, at.y + size.y);
        ImGui::End();
        panel.band = height;
    }

    if (v.picked) { // the marked pixel, where the window shows it
        float r[4];
        frame_rect(ww, wh, v.width, v.height, r);
        float x = r[0] + (v.pixel[0] + 0.5f) * r[2] / v.width, y = r[1] + (v.pixel[1] + 0.5f) * r[3] / v.height;
        ImDrawList *d = ImGui::GetBackgroundDrawList();
        d->AddLine(ImVec2(x - 7, y), ImVec2(x + 7, y), IM_COL32(255, 80, 80, 255), 2);
        d->AddLine(ImVec2(x, y - 7), ImVec2(x, y + 7), IM_COL32(255, 80, 80, 255), 2);
    }
}

void build(const bl_run_view &v)
{
    const bl_sample *s = v.sample;
    int passes[BL_MAX_PASSES], n = bl_method_passes(s, v.method, passes); // as --list-passes lists them
    // Narrow, at the left edge, each part collapsible, and the whole folded to its title bar in a
    // small window: the frame stays in view (the panel over 05's sphere hid what it explains).
    int ww = 0, wh = 0;
    glfwGetWindowSize(panel.window, &ww, &wh);
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowCollapsed(ww < 900, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f); // the frame shows through
    bool expanded = ImGui::Begin(s->name, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    item("panel");
    if (!expanded) { // folded to its title bar: nothing of it to lay out
        panel.column = 0;
        ImGui::End();
        picked_pixel(v, ww, wh);
        return;
    }
    ImGui::PushTextWrapPos(262);
    ImGui::PushItemWidth(110);
    ImGui::TextWrapped("%s", s->summary);

    // The method: a combo, as --method.
    const char *method_names[BL_MAX_METHODS];
    for (int m = 0; m < s->method_count && m < BL_MAX_METHODS; m++)
        method_names[m] = s->methods[m].name;
    ImGui::SetNextItemWidth(widest(method_names, std::min(s->method_count, (int)BL_MAX_METHODS)));
    if (ImGui::BeginCombo("##method", s->methods[v.method].name)) {
        for (int m = 0; m < s->method_count; m++) {
            if (ImGui::Selectable(s->methods[m].name, m == v.method) && m != v.method)
                panel.calls.request_method(m);
            if (panel.print_items) {
                std::string name = std::string("method ") + s->methods[m].name;
                item(name.c_str());
            }
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%s", s->methods[m].summary);
        }
        ImGui::EndCombo();
    }
    item("method");
    ImGui::SameLine();
    ImGui::TextUnformatted("method (M)");
    ImGui::TextDisabled("%s", s->methods[v.method].summary);

    // The passes: click one to stop after it, as --pass or the keys 1-9, [ and ].
    if (ImGui::CollapsingHeader("passes", ImGuiTreeNodeFlags_DefaultOpen)) {
        char label[160];
        if (n > 1)
            std::snprintf(label, sizeof label, "all %d passes", n);
        else
            std::snprintf(label, sizeof label, "all (its only pass)");
        if (ImGui::Selectable(label, v.stop < 0))
            panel.calls.request_pass(-1);
        item("pass all");
        for (int i = 0; i < n; i++) {
            std::snprintf(label, sizeof label, "%2d %s", i + 1, s->passes[passes[i]].name);
            if (ImGui::Selectable(label, v.stop == i))
                panel.calls.request_pass(i);
            char name[32];
            std::snprintf(name, sizeof name, "pass %d", i + 1);
            item(name);
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("%s", s->passes[passes[i]].summary);
        }
        if (v.stop >= 0 && v.stop < n) {
            ImGui::TextWrapped("pass %d: %s", v.stop + 1, s->passes[passes[v.stop]].summary);
            std::string blend = v.blend;
            for (char &c : blend)
                c = c == '\n' ? ' ' : c;
            ImGui::TextWrapped("blend: %s%s", blend.c_str(), v.mixed ? " (and others)" : "");
            blend_fields(v, s->passes[passes[v.stop]].name);
        }
        bool term = v.show_term, paused = v.paused;
        if (ImGui::Checkbox("the term alone (T)", &term))
            panel.calls.request_key('T');
        item("term");
        if (ImGui::Checkbox("pause (Space)", &paused))
            panel.calls.request_key(' ');
        item("pause");
        ImGui::SameLine();
        ImGui::Text("time %.2f s", v.time);
    }
    // The frame time, and its last two seconds.
    panel.frame_ms[panel.frame_ms_next] = (float)v.frame_ms;
    panel.frame_ms_next = (panel.frame_ms_next + 1) % IM_ARRAYSIZE(panel.frame_ms);
    char overlay[48];
    std::snprintf(overlay, sizeof overlay, "%.2f ms", v.frame_ms);
    ImGui::PlotLines("frame", panel.frame_ms, IM_ARRAYSIZE(panel.frame_ms), panel.frame_ms_next, overlay, 0.0f, FLT_MAX,
                     ImVec2(0, 32));

    // Speed against error: the samples a pixel (--samples, A), and the frame's difference from the
    // truth (D), with how far the truth has come or its PSNR.
    if (ImGui::CollapsingHeader("against the truth")) {
        char shown[32];
        std::snprintf(shown, sizeof shown, "%d sample%s a pixel", v.samples, v.samples > 1 ? "s" : "");
        if (ImGui::BeginCombo("##samples", shown)) {
            for (int n = 1; n <= 8 && n <= v.max_samples; n *= 2) {
                char choice[32];
                std::snprintf(choice, sizeof choice, "%d sample%s a pixel", n, n > 1 ? "s" : "");
                if (ImGui::Selectable(choice, n == v.samples) && n != v.samples)
                    panel.calls.request_samples(n);
                if (panel.print_items) {
                    std::string name = std::string("samples ") + std::to_string(n);
                    item(name.c_str());
                }
            }
            ImGui::EndCombo();
        }
        item("samples");
        ImGui::SameLine();
        ImGui::TextUnformatted("--samples (A)");
        bool truth = v.truth;
        if (ImGui::Checkbox("vs the truth (D)", &truth))
            panel.calls.request_key('D');
        item("truth");
        if (v.truth && v.truth_status && v.truth_status[0])
            ImGui::TextWrapped("%s", v.truth_status);
    }

    if (s->option_count && ImGui::CollapsingHeader("options", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (int i = 0; i < s->option_count; i++) {
            if (i == v.option) { // the one O picked, which + and - step
                ImGui::TextColored(ImVec4(1, 0.85f, 0.3f, 1), "O picked %s: + and - step it", s->options[i].name);
                item("option picked");
            }
            option_widget(s->options[i], i);
        }
    }
    if (v.status && v.status[0])
        ImGui::TextWrapped("%s", v.status);

    ImGui::TextDisabled(v.picked ? "the clicked pixel: its history beside" : "Ctrl+click: a pixel's history");
    if (s->keys_help) // the sample's own keys, in the words of its --help
        ImGui::TextWrapped("its keys: %s", s->keys_help);
    ImGui::TextDisabled("H hides this panel; keys: --help");
    ImGui::PopItemWidth();
    ImGui::PopTextWrapPos();
    ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    print_rect("window panel", at.x, at.y, at.x + size.x, at.y + size.y);
    panel.column = at.x + size.x + 8;
    ImGui::End();

    picked_pixel(v, ww, wh);
    float r[4];
    frame_rect(ww, wh, v.width, v.height, r);
    print_rect("window frame", r[0], r[1], r[0] + r[2], r[1] + r[3]);
}

// No C++ exception may cross into C: each entry point catches, says what went wrong in words that
// allocate nothing (the exception may be std::bad_alloc), and the panel gives way to the HUD's text.
void describe(const char *what, char *err, size_t errlen) noexcept
{
    try {
        throw;
    } catch (const std::bad_alloc &) {
        std::snprintf(err, errlen, "%s: out of memory", what);
    } catch (const std::exception &e) {
        std::snprintf(err, errlen, "%s: %s", what, e.what());
    } catch (...) {
        std::snprintf(err, errlen, "%s failed", what);
    }
}

} // namespace

static bool open_panel(void *glfw_window, const bl_panel_calls *calls, char *err, size_t errlen);
static bool draw_panel();

extern "C" bool bl_panel_open(void *glfw_window, const bl_panel_calls *calls, char *err, size_t errlen)
{
    try {
        return open_panel(glfw_window, calls, err, errlen);
    } catch (...) {
        describe("Dear ImGui", err, errlen);
        if (ImGui::GetCurrentContext())
            ImGui::DestroyContext();
        return false;
    }
}

extern "C" bool bl_panel_draw(void)
{
    if (panel.failed)
        return false;
    try {
        return draw_panel();
    } catch (...) {
        char why[160];
        describe("the panel (Dear ImGui)", why, sizeof why);
        std::fprintf(stderr, "glfw: %s; the HUD's text instead\n", why);
        panel.failed = true; // mid-frame: nothing more of Dear ImGui's is called but its context's end
        return false;
    }
}

static bool open_panel(void *glfw_window, const bl_panel_calls *calls, char *err, size_t errlen)
{
    panel = panel_state();
    panel.window = static_cast<GLFWwindow *>(glfw_window);
    panel.calls = *calls;
    const char *items = std::getenv("BL_PANEL_ITEMS"), *clicks = std::getenv("BL_PANEL_CLICK");
    panel.print_items = items && *items && std::strcmp(items, "0") != 0;
    for (const char *p = clicks; p && *p;) {
        click c;
        int used = 0;
        if (std::sscanf(p, "%d:%f,%f%n", &c.frame, &c.x, &c.y, &used) != 3 || c.frame < 0 ||
            (p[used] && p[used] != ',')) {
            std::snprintf(err, errlen, "BL_PANEL_CLICK: expected N:X,Y[,N:X,Y...], got '%s'", clicks);
            return false;
        }
        panel.clicks.push_back(c);
        p += used + (p[used] == ',');
    }
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini left in the learner's folder
    ImGui::StyleColorsDark();
    // Installs its callbacks over the window's own, and calls those too (backend_glfw.c's).
    if (!ImGui_ImplGlfw_InitForOpenGL(panel.window, true) || !ImGui_ImplOpenGL3_Init("#version 330 core")) {
        std::snprintf(err, errlen, "Dear ImGui's GLFW or OpenGL 3 backend did not start");
        ImGui::DestroyContext();
        return false;
    }
    return true;
}

static bool draw_panel()
{
    bl_run_view v;
    if (!panel.calls.view(&v) || !v.shown) {
        panel.column = panel.band = 0; // hidden (H): the frame has the whole window
        return false;
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    inject_clicks();
    ImGui::NewFrame();
    build(v);
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    panel.frame++;
    return true;
}

extern "C" void bl_panel_frame_area(int window_width, int window_height, int frame_width, int frame_height,
                                    float rect[4])
{
    frame_rect(window_width, window_height, frame_width, frame_height, rect);
}

extern "C" bool bl_panel_wants_mouse(void)
{
    return !panel.failed && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse;
}

extern "C" bool bl_panel_wants_keys(void)
{
    return !panel.failed && ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard;
}

extern "C" void bl_panel_close(void)
{
    if (!ImGui::GetCurrentContext())
        return;
    try {
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
    } catch (...) {
        // Nothing to say at the end of the run: the context goes anyway.
    }
    ImGui::DestroyContext();
}
