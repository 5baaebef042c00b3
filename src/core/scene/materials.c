/* materials.c - the material presets (see materials.h). */
#include "core/scene/materials.h"

#include <stdio.h>
#include <string.h>

#include "core/math/parse.h"

#define RGB1(r, g, b) {(r), (g), (b), 1.0f}
#define BLACK RGB1(0.0f, 0.0f, 0.0f)
/* ambient, diffuse, specular (RGB, alpha 1), shininess as a fraction of
 * 128, no emission.  The fraction is the Red Book's convention: its
 * teapots.c passes shine * 128.0 to glMaterialf, and TEAPOTS rows are its
 * 24 materials (gems, six metals, six plastics, six rubbers), the ten
 * coloured plastics and rubbers found there only.  McReynolds & Blythe
 * and Nate Robins' lightmaterial tutor give GL's shininess directly
 * (brass 27.8974, chrome and polished bronze 76.8); MB rows are the
 * polished metals and pewter they add, written here as that value over
 * 128 so that every row reads alike.  The numbers match both sources. */
#define ROW(n, src, ar, ag, ab, dr, dg, db, sr, sg, sb, frac)                                \
    {n, src, {RGB1(ar, ag, ab), RGB1(dr, dg, db), RGB1(sr, sg, sb), BLACK, (frac) * 128.0f}}
#define TEAPOTS(n, ...) ROW(n, "Red Book teapots.c", __VA_ARGS__)
#define MB(n, ...) ROW(n, "McReynolds & Blythe", __VA_ARGS__)

static const sl_material_preset presets[] = {
    /* Slides 66-67: the lab's own material, diffuse only. */
    {"lecture", "slides 66-67",
     {RGB1(0.8f, 0.6f, 0.4f), RGB1(0.8f, 0.6f, 0.4f), BLACK, BLACK, 20.0f}},
    /* Slides 5 and 26: blue with a white highlight, shininess 5 (slide 5
     * sets GL_AMBIENT twice; slide 26 has the intended GL_DIFFUSE). */
    {"slide5", "slides 5 and 26",
     {RGB1(0.1f, 0.5f, 0.8f), RGB1(0.1f, 0.5f, 0.8f), RGB1(1.0f, 1.0f, 1.0f), BLACK, 5.0f}},
    /* What GL starts with (OpenGL 2.1 table 6.8). */
    {"gl-default", "GL's initial material",
     {RGB1(0.2f, 0.2f, 0.2f), RGB1(0.8f, 0.8f, 0.8f), BLACK, BLACK, 0.0f}},
    TEAPOTS("emerald", 0.0215f, 0.1745f, 0.0215f, 0.07568f, 0.61424f, 0.07568f, 0.633f, 0.727811f,
          0.633f, 0.6f),
    TEAPOTS("jade", 0.135f, 0.2225f, 0.1575f, 0.54f, 0.89f, 0.63f, 0.316228f, 0.316228f, 0.316228f,
          0.1f),
    TEAPOTS("obsidian", 0.05375f, 0.05f, 0.06625f, 0.18275f, 0.17f, 0.22525f, 0.332741f, 0.328634f,
          0.346435f, 0.3f),
    TEAPOTS("pearl", 0.25f, 0.20725f, 0.20725f, 1.0f, 0.829f, 0.829f, 0.296648f, 0.296648f,
          0.296648f, 0.088f),
    TEAPOTS("ruby", 0.1745f, 0.01175f, 0.01175f, 0.61424f, 0.04136f, 0.04136f, 0.727811f, 0.626959f,
          0.626959f, 0.6f),
    TEAPOTS("turquoise", 0.1f, 0.18725f, 0.1745f, 0.396f, 0.74151f, 0.69102f, 0.297254f, 0.30829f,
          0.306678f, 0.1f),
    TEAPOTS("brass", 0.329412f, 0.223529f, 0.027451f, 0.780392f, 0.568627f, 0.113725f, 0.992157f,
          0.941176f, 0.807843f, 0.21794872f),
    TEAPOTS("bronze", 0.2125f, 0.1275f, 0.054f, 0.714f, 0.4284f, 0.18144f, 0.393548f, 0.271906f,
          0.166721f, 0.2f),
    MB("polished-bronze", 0.25f, 0.148f, 0.06475f, 0.4f, 0.2368f, 0.1036f, 0.774597f,
          0.458561f, 0.200621f, 0.6f),
    TEAPOTS("chrome", 0.25f, 0.25f, 0.25f, 0.4f, 0.4f, 0.4f, 0.774597f, 0.774597f, 0.774597f, 0.6f),
    TEAPOTS("copper", 0.19125f, 0.0735f, 0.0225f, 0.7038f, 0.27048f, 0.0828f, 0.256777f, 0.137622f,
          0.086014f, 0.1f),
    MB("polished-copper", 0.2295f, 0.08825f, 0.0275f, 0.5508f, 0.2118f, 0.066f, 0.580594f,
          0.223257f, 0.0695701f, 0.4f),
    TEAPOTS("gold", 0.24725f, 0.1995f, 0.0745f, 0.75164f, 0.60648f, 0.22648f, 0.628281f, 0.555802f,
          0.366065f, 0.4f),
    MB("polished-gold", 0.24725f, 0.2245f, 0.0645f, 0.34615f, 0.3143f, 0.0903f, 0.797357f,
          0.723991f, 0.208006f, 0.65f),
    /* Pewter: McReynolds & Blythe's 9.84615, over 128. */
    MB("pewter", 0.105882f, 0.058824f, 0.113725f, 0.427451f, 0.470588f, 0.541176f, 0.333333f,
          0.333333f, 0.521569f, 0.07692304f),
    TEAPOTS("silver", 0.19225f, 0.19225f, 0.19225f, 0.50754f, 0.50754f, 0.50754f, 0.508273f,
          0.508273f, 0.508273f, 0.4f),
    MB("polished-silver", 0.23125f, 0.23125f, 0.23125f, 0.2775f, 0.2775f, 0.2775f, 0.773911f,
          0.773911f, 0.773911f, 0.7f),
    TEAPOTS("black-plastic", 0.0f, 0.0f, 0.0f, 0.01f, 0.01f, 0.01f, 0.5f, 0.5f, 0.5f, 0.25f),
    TEAPOTS("cyan-plastic", 0.0f, 0.1f, 0.06f, 0.0f, 0.50980392f, 0.50980392f, 0.50196078f,
          0.50196078f, 0.50196078f, 0.25f),
    TEAPOTS("green-plastic", 0.0f, 0.0f, 0.0f, 0.1f, 0.35f, 0.1f, 0.45f, 0.55f, 0.45f, 0.25f),
    TEAPOTS("red-plastic", 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.7f, 0.6f, 0.6f, 0.25f),
    TEAPOTS("white-plastic", 0.0f, 0.0f, 0.0f, 0.55f, 0.55f, 0.55f, 0.7f, 0.7f, 0.7f, 0.25f),
    TEAPOTS("yellow-plastic", 0.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.0f, 0.6f, 0.6f, 0.5f, 0.25f),
    TEAPOTS("black-rubber", 0.02f, 0.02f, 0.02f, 0.01f, 0.01f, 0.01f, 0.4f, 0.4f, 0.4f, 0.078125f),
    TEAPOTS("cyan-rubber", 0.0f, 0.05f, 0.05f, 0.4f, 0.5f, 0.5f, 0.04f, 0.7f, 0.7f, 0.078125f),
    TEAPOTS("green-rubber", 0.0f, 0.05f, 0.0f, 0.4f, 0.5f, 0.4f, 0.04f, 0.7f, 0.04f, 0.078125f),
    TEAPOTS("red-rubber", 0.05f, 0.0f, 0.0f, 0.5f, 0.4f, 0.4f, 0.7f, 0.04f, 0.04f, 0.078125f),
    TEAPOTS("white-rubber", 0.05f, 0.05f, 0.05f, 0.5f, 0.5f, 0.5f, 0.7f, 0.7f, 0.7f, 0.078125f),
    TEAPOTS("yellow-rubber", 0.05f, 0.05f, 0.0f, 0.5f, 0.5f, 0.4f, 0.7f, 0.7f, 0.04f, 0.078125f),
};
#define COUNT ((int)(sizeof presets / sizeof presets[0]))

int sl_material_count(void) { return COUNT; }

const sl_material_preset *sl_material_at(int i)
{
    return i >= 0 && i < COUNT ? &presets[i] : NULL;
}

int sl_material_find(const char *name)
{
    for (int i = 0; i < COUNT; i++)
        if (strcmp(presets[i].name, name) == 0)
            return i;
    return -1;
}

static const char *preset_name(int i)
{
    return presets[i].name;
}

const char *sl_material_list(char *buf, size_t size)
{
    return sl_list_names(buf, size, COUNT, preset_name);
}
