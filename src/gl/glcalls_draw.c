/* glcalls_draw.c - the window's GL-call panel: sl_glcalls_panel's text
 * over the picture, in the built-in font (see glcalls.h). */
#include <GL/gl.h>
#include <stdlib.h>
#include <string.h>

#include "core/codegen/glcalls.h"
#include "gl/text.h"
#include "gl/glcalls_draw.h"

void sl_glcalls_draw(const sl_frame *f, int w, int h, int top_margin)
{
    static const float back[4] = {0.0f, 0.0f, 0.0f, 0.75f};
    static const float call[3] = {1.0f, 1.0f, 1.0f};
    static const float data[3] = {0.6f, 0.9f, 1.0f};
    static const float note[3] = {0.6f, 0.6f, 0.6f};
    char *text = sl_glcalls_panel(f, w, h);
    if (!text)
        return;
    int lines = 0, widest = 0;
    for (char *p = text; *p;) {
        char *nl = strchr(p, '\n');
        int len = nl ? (int)(nl - p) : (int)strlen(p);
        widest = len > widest ? len : widest;
        lines++;
        p = nl ? nl + 1 : p + len;
    }
    if (top_margin < 0)
        top_margin = 0;
    int top = h - top_margin;
    int fit = (top - 8) / SL_TEXT_LINE_H;
    if (fit < 1) {
        free(text);
        return;
    }
    int shown = lines <= fit ? lines : fit;
    /* The code in the mono face's cells, as the window's panel. */
    const int cell = sl_code_cell_w(1.0f);
    const float em = sl_code_em(cell);
    int pw = widest * cell + 12;
    int x = w - pw > 0 ? w - pw : 0;
    sl_text_begin(w, h);
    sl_text_panel(x, top - shown * SL_TEXT_LINE_H - 8, pw, shown * SL_TEXT_LINE_H + 8, back);
    int row = 0;
    for (char *p = text; *p && row < shown; row++) {
        char *nl = strchr(p, '\n');
        if (nl)
            *nl = '\0';
        const float *rgb = strncmp(p, "GLfloat", 7) == 0 ? data : p[0] == '/' ? note : call;
        if (row == shown - 1 && shown < lines) {
            static const char more[] = "... (a taller window shows the rest)";
            sl_text_draw_cells(em, cell, x + 6, top - (row + 1) * SL_TEXT_LINE_H, more, note);
            break;
        }
        sl_text_draw_cells(em, cell, x + 6, top - (row + 1) * SL_TEXT_LINE_H, p, rgb);
        p = nl ? nl + 1 : p + strlen(p);
    }
    free(text);
}
