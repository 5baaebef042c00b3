/* cli_usage.c - --help (see cli_usage.h). */
#include "core/formats/cli_usage.h"

#include <string.h>

#include "core/lab/lab.h"
#include "core/lab/keys.h"
#include "core/scene/scene.h"
#include "core/state/fields.h"

/* "  --flag ARG          text", the text wrapped at 80 columns under
 * itself. */
static void option(FILE *f, const char *flag, const char *arg, const char *text)
{
    char opt[64];
    snprintf(opt, sizeof opt, "%s%s%s", flag, arg ? " " : "", arg ? arg : "");
    fprintf(f, "  %-20s", opt);
    int col = 22;
    if ((int)strlen(opt) > 19) {
        fprintf(f, "\n%22s", "");
    }
    for (const char *w = text; *w;) {
        while (*w == ' ')
            w++;
        size_t n = strcspn(w, " ");
        if (!n)
            break;
        if (col > 22 && col + 1 + (int)n > 80) {
            fprintf(f, "\n%22s", "");
            col = 22;
        }
        fprintf(f, "%s%.*s", col > 22 ? " " : "", (int)n, w);
        col += (col > 22) + (int)n;
        w += n;
    }
    fprintf(f, "\n");
}

void sl_cli_usage(FILE *f, sl_front front)
{
    const bool lab = front == SL_FRONT_LAB;
    char names[1024]; /* every preset name, comma-separated */
    char text[1024];
    fprintf(f, "usage: %s [options]\n%s\n\nstate (the same in shading-render and shading-lab):\n",
            lab ? "shading-lab" : "shading-render",
            lab ? "The lighting and shading lab in a window (keys: press h)."
                : "Renders the lab's state headless (OSMesa) into a PNG.");
    /* The picture's fields, then the flags that set the scene and the
     * image rather than a field. */
    for (int k = 0; k < sl_field_count(); k++) {
        const sl_field *fd = sl_field_at(k);
        if (fd->flag)
            option(f, fd->flag, fd->arg, sl_field_help(fd, text, sizeof text));
    }
    snprintf(text, sizeof text, "a preset (%s) or a scene file; a saved state's [view] applies "
             "where --scene stands: later flags override it",
             sl_scene_preset_list(names, sizeof names));
    option(f, "--scene", "S", text);
    option(f, "--keys", "SEQ", "keys applied in order after the flags, as in the window; <left> "
           "<right> <up> <down> <esc> <space> <lt> <gt> name the others, <s-left> <s-right> "
           "<s-up> <s-down> the Shift+arrows");
    snprintf(text, sizeof text, "%s (default %s)", lab ? "window size" : "image size",
             lab ? "600x600" : "512x512");
    option(f, "--size", "WxH", text);
    option(f, "--light-frame", "F", "where every light is set: world (default), eye or model");
    option(f, "--light-angle", "A", "light 0 turned A degrees about the y axis (the O key's "
           "motion)");
    option(f, "--back-material", "M", "the back faces' own material (GL_BACK), a preset, seen "
           "inside the cut-open sphere with two-sided lighting; front (the default): "
           "GL_FRONT_AND_BACK, the front's (the K key)");
    if (lab)
        fprintf(f,
                "  --no-hud            start without the overlay (h still shows the keys)\n"
                "  --text-scale N      HUD, help and panel text 1-4 times the font (default: by\n"
                "                      the window's size; the > key)\n"
                "  --bench-frames N    draw N frames as fast as possible, print fps, exit\n"
                "  --trace             print a line per key and per frame drawn (for tests)\n");
    else
        fprintf(f,
                "\noutput:\n"
                "  -o FILE.png         write the image (atomically: a failed run leaves FILE as it was;\n"
                "                      through a symlink to its target; a FIFO or device in place);\n"
                "                      -o - writes it to standard output\n"
                "  --stats             print key=value lines (mode, depth, triangles, vertices, times)\n"
                "  --error             --stats plus rmse= max= psnr= interior_rmse= interior_max=\n"
                "                      silhouette_px= of the image against the reference (8-bit levels)\n"
                "  --frames N          render N frames; --stats reports their median frame_ms\n"
                "  --save-state F.ini  write the state after the flags and --keys as a scene file\n"
                "                      with a [view] section: --scene F.ini draws the same image\n"
                "  --export-c FILE.c   write the state as a standalone C program in the lecture's\n"
                "                      style (GLUT; -DSHADING_EXPORT_HEADLESS -lOSMesa: writes a PPM)\n");
    fprintf(f,
            "\nthe guided tour (tours/lecture10.ini, docs/tour.md):\n"
            "  --tour FILE         load a tour: PgDn and PgUp (<pgdn> <pgup>) walk its steps\n"
            "  --step N            show step N of the tour: its state replaces the state flags,\n"
            "                      --keys apply after it\n");
    if (!lab)
        fprintf(f,
                "  --all --out DIR     every step into DIR/step-NN-slide-SS.png, its caption in a\n"
                "                      strip above the picture (--size is the picture's), and\n"
                "                      DIR/captions.txt\n");
    fprintf(f,
            "\nexercises (exercises/lecture10.ini, docs/exercises.md):\n"
            "  --exercise FILE     load exercises: . and , walk them, H shows a hint; the\n"
            "                      first is shown (--step N: exercise N when there is no --tour)\n");
    if (!lab)
        fprintf(f,
                "  --check STATE.ini   grade a saved state against each exercise's target:\n"
                "                      exercise=ID rmse= max= pass= lines; exit 0 when it passes\n"
                "                      (exercise --step N, else the one the state names, else\n"
                "                      any), 1 when not\n");
    fprintf(f,
            "  --help              this text\n"
            "  --version           the version\n\n"
            "exit status: 0 done, 1 runtime failure, 2 bad usage or bad input\n");
    /* The window's keys, from the key and mode tables (the help overlay's
     * lines): --keys takes them, and the README's table is checked
     * against this list. */
    sl_help_row rows[160];
    size_t n = sl_lab_help(rows, sizeof rows / sizeof rows[0]);
    fprintf(f, "\nkeys (the window's, and --keys; named keys: %s):\n", sl_keys_named_list());
    for (size_t i = 0; i < n; i++)
        fprintf(f, "  %-20s  %s\n", rows[i].keys, rows[i].what);
}

