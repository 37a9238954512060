/* PNG files through libpng: 8-bit RGB out (atomically, with the renderer in text chunks), any
 * common PNG in. */
#include "viewer.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <png.h>

#define KEY_RENDERER "GL_RENDERER"
#define KEY_VERSION "GL_VERSION"

int tnv_image_alloc(tnv_image *img, int w, int h)
{
    memset(img, 0, sizeof *img);
    if (w < 1 || h < 1 || w > TNV_MAX_SIZE || h > TNV_MAX_SIZE)
        return tnv_fail("image size %dx%d out of range (1..%d)", w, h, TNV_MAX_SIZE);
    img->rgb = calloc((size_t)w * (size_t)h, 3);
    if (!img->rgb)
        return tnv_fail("out of memory for a %dx%d image", w, h);
    img->width = w;
    img->height = h;
    return 0;
}

void tnv_image_free(tnv_image *img)
{
    if (!img)
        return;
    free(img->rgb);
    img->rgb = NULL;
    img->width = img->height = 0;
}

/* writes the encoded image to an open file; 0 on success (libpng reports through longjmp) */
static int encode(FILE *f, const tnv_image *img)
{
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    png_text text[2];
    int y, ntext = 0;
    if (!png || !info) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return -1;
    }
    png_init_io(png, f);
    /* frames are mostly flat colour: light compression is nearly as small and much faster */
    png_set_compression_level(png, 3);
    png_set_IHDR(png, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    memset(text, 0, sizeof text);
    if (img->renderer[0]) {
        text[ntext].compression = PNG_TEXT_COMPRESSION_NONE;
        text[ntext].key = (png_charp)KEY_RENDERER;
        text[ntext].text = (png_charp)img->renderer;
        ntext++;
    }
    if (img->version[0]) {
        text[ntext].compression = PNG_TEXT_COMPRESSION_NONE;
        text[ntext].key = (png_charp)KEY_VERSION;
        text[ntext].text = (png_charp)img->version;
        ntext++;
    }
    if (ntext)
        png_set_text(png, info, text, ntext);
    png_write_info(png, info);
    for (y = 0; y < img->height; y++)
        png_write_row(png, img->rgb + (size_t)y * (size_t)img->width * 3);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return 0;
}

int tnv_png_write(const char *path, const tnv_image *img)
{
    tn_atomic_file f;
    tn_error err;
    tn_error_clear(&err);
    if (tn_atomic_open(&f, path, &err) != TN_OK)
        return tnv_fail_error(&err);
    if (encode(f.fp, img) != 0) {
        tn_atomic_abort(&f);
        return tnv_fail_at(path, 0, "encoding the PNG failed");
    }
    return tn_atomic_commit(&f, &err) == TN_OK ? 0 : tnv_fail_error(&err);
}

int tnv_png_read(const char *path, tnv_image *img)
{
    FILE *f = fopen(path, "rb");
    png_structp png = NULL;
    png_infop info = NULL;
    png_bytep *rows = NULL;
    png_textp text;
    unsigned char sig[8];
    int y, ntext, i;
    png_uint_32 w, h;
    memset(img, 0, sizeof *img);
    if (!f)
        return tnv_fail_at(path, 0, "cannot open: %s", strerror(errno));
    if (fread(sig, 1, 8, f) != 8 || png_sig_cmp(sig, 0, 8)) {
        fclose(f);
        return tnv_fail_at(path, 0, "not a PNG file");
    }
    png = png_create_read_struct(PNG_LIBPNG_VER_STRING, NULL, NULL, NULL);
    info = png ? png_create_info_struct(png) : NULL;
    if (!png || !info) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return tnv_fail("out of memory reading %s", path);
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        free(rows);
        tnv_image_free(img);
        return tnv_fail_at(path, 0, "corrupt PNG");
    }
    png_init_io(png, f);
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    /* normalize every layout to 8-bit RGB */
    png_set_strip_16(png);
    png_set_strip_alpha(png);
    png_set_palette_to_rgb(png);
    png_set_expand_gray_1_2_4_to_8(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    w = png_get_image_width(png, info);
    h = png_get_image_height(png, info);
    if (w < 1 || h < 1 || w > TNV_MAX_SIZE || h > TNV_MAX_SIZE ||
        png_get_rowbytes(png, info) != (size_t)w * 3) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return tnv_fail_at(path, 0, "unsupported PNG layout or size");
    }
    if (tnv_image_alloc(img, (int)w, (int)h)) {
        png_destroy_read_struct(&png, &info, NULL);
        fclose(f);
        return -1;
    }
    rows = malloc(sizeof *rows * h);
    if (!rows)
        png_error(png, "out of memory");
    for (y = 0; y < (int)h; y++)
        rows[y] = img->rgb + (size_t)y * w * 3;
    png_read_image(png, rows);
    png_read_end(png, info);
    if (png_get_text(png, info, &text, &ntext) > 0) {
        for (i = 0; i < ntext; i++) {
            if (!strcmp(text[i].key, KEY_RENDERER))
                snprintf(img->renderer, sizeof img->renderer, "%s", text[i].text);
            else if (!strcmp(text[i].key, KEY_VERSION))
                snprintf(img->version, sizeof img->version, "%s", text[i].text);
        }
    }
    free(rows);
    png_destroy_read_struct(&png, &info, NULL);
    fclose(f);
    return 0;
}
