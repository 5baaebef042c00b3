/*
 * web_png.c - core/image/png.h for the browser build, in place of png.c.
 *
 * libpng needs zlib, and the browser build has neither (Emscripten's ports
 * cannot be fetched; scripts/web.sh).  A PNG may store its image data in
 * uncompressed deflate blocks (RFC 1951, 3.2.4), so writing needs only the
 * two checksums; the files are larger, never different in pixels.  The
 * page that shows or downloads them re-encodes nothing.  Reading PNGs is
 * no use of the lab's in a browser and fails with a reason.
 */
#include "core/image/png.h"

#include <stdio.h>
#include <string.h>

#include "core/image/file_write.h"

static uint32_t crc_table[256];

static uint32_t crc32_update(uint32_t crc, const uint8_t *p, size_t n)
{
    if (!crc_table[1])
        for (uint32_t i = 0; i < 256; i++) {
            uint32_t c = i;
            for (int k = 0; k < 8; k++)
                c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
            crc_table[i] = c;
        }
    crc = ~crc;
    while (n--)
        crc = crc_table[(crc ^ *p++) & 0xff] ^ (crc >> 8);
    return ~crc;
}

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

/* A chunk whose data is written by the caller in pieces: length, type,
 * then data through chunk_data, then chunk_end's CRC. */
typedef struct chunk {
    FILE *f;
    uint32_t crc;
    bool ok;
} chunk;

static void chunk_data(chunk *c, const void *p, size_t n)
{
    c->crc = crc32_update(c->crc, p, n);
    c->ok = c->ok && fwrite(p, 1, n, c->f) == n;
}

static chunk chunk_begin(FILE *f, const char type[4], uint32_t len)
{
    uint8_t b[4];
    put32(b, len);
    chunk c = {f, 0, fwrite(b, 1, 4, f) == 4};
    chunk_data(&c, type, 4);
    return c;
}

static bool chunk_end(chunk *c)
{
    uint8_t b[4];
    put32(b, c->crc);
    return c->ok && fwrite(b, 1, 4, c->f) == 4;
}

static bool emit_png(FILE *f, void *ctx, char *err, size_t errlen)
{
    const sl_image *img = ctx;
    static const uint8_t sig[8] = {137, 'P', 'N', 'G', 13, 10, 26, 10};
    const size_t row = (size_t)img->width * 3 + 1; /* filter byte + RGB */
    const size_t raw = row * (size_t)img->height;
    const size_t blocks = raw / 65535 + 1; /* the last may be short or empty */
    const size_t idat = 2 + raw + 5 * blocks + 4;
    if (idat > 0x7fffffffu) {
        snprintf(err, errlen, "a %dx%d image is too large for one PNG chunk", img->width,
                 img->height);
        return false;
    }
    uint8_t ihdr[13] = {0};
    put32(ihdr, (uint32_t)img->width);
    put32(ihdr + 4, (uint32_t)img->height);
    ihdr[8] = 8; /* bits per channel */
    ihdr[9] = 2; /* RGB */
    bool ok = fwrite(sig, 1, 8, f) == 8;
    chunk c = chunk_begin(f, "IHDR", 13);
    chunk_data(&c, ihdr, 13);
    ok = chunk_end(&c) && ok;

    c = chunk_begin(f, "IDAT", (uint32_t)idat);
    static const uint8_t zhdr[2] = {0x78, 0x01}; /* deflate, 32K window, no dictionary */
    chunk_data(&c, zhdr, 2);
    uint32_t a = 1, b = 0; /* Adler-32 of the raw stream (RFC 1950) */
    size_t left = raw, y = 0, x = 0; /* x: the byte within the current row */
    for (size_t k = 0; k < blocks; k++) {
        const size_t n = left < 65535 ? left : 65535;
        const uint8_t bh[5] = {(uint8_t)(k + 1 == blocks), (uint8_t)n, (uint8_t)(n >> 8),
                               (uint8_t)~n, (uint8_t)(~n >> 8)};
        chunk_data(&c, bh, 5);
        for (size_t done = 0; done < n;) {
            const uint8_t zero = 0; /* filter type 0, none */
            const uint8_t *p = &zero;
            size_t m = 1;
            if (x > 0) {
                p = img->pixels + y * (row - 1) + (x - 1);
                m = row - x < n - done ? row - x : n - done;
            }
            for (size_t i = 0; i < m; i++) {
                a = (a + p[i]) % 65521u;
                b = (b + a) % 65521u;
            }
            chunk_data(&c, p, m);
            done += m;
            x += m;
            if (x == row) {
                x = 0;
                y++;
            }
        }
        left -= n;
    }
    uint8_t ad[4];
    put32(ad, b << 16 | a);
    chunk_data(&c, ad, 4);
    ok = chunk_end(&c) && ok;
    c = chunk_begin(f, "IEND", 0);
    ok = chunk_end(&c) && ok;
    if (!ok)
        snprintf(err, errlen, "write failed");
    return ok;
}

bool sl_png_write(const char *path, const sl_image *img, char *err, size_t errlen)
{
    char why[200];
    if (!path || !*path) {
        snprintf(err, errlen, "cannot write '': the file name is empty: expected a path");
        return false;
    }
    if (!img || !img->pixels) {
        snprintf(err, errlen, "cannot write '%.240s': no image to write", path);
        return false;
    }
    if (!sl_image_size_ok(img->width, img->height, why, sizeof why)) {
        snprintf(err, errlen, "cannot write '%.240s': %s", path, why);
        return false;
    }
    return sl_write_file(path, emit_png, (void *)img, NULL, err, errlen);
}

bool sl_png_read_mem(const uint8_t *data, size_t size, sl_image *out, char *err, size_t errlen)
{
    (void)data;
    (void)size;
    (void)out;
    snprintf(err, errlen, "reading a PNG: not available in the browser build (no zlib)");
    return false;
}

bool sl_png_read(const char *path, sl_image *out, char *err, size_t errlen)
{
    (void)out;
    snprintf(err, errlen, "cannot read '%.240s': reading a PNG is not available in the browser build",
             path);
    return false;
}
