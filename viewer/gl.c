/* What both back ends share: reading pixels, naming the renderer, pinning the rasterizer. */
#include "viewer.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GL/gl.h>

int tnv_fail_error(const tn_error *err)
{
    char buf[1024];
    tn_error_format(err, buf, sizeof buf);
    fprintf(stderr, "tentou-view: %s\n", buf);
    return -1;
}

/* the message into err, then the one format: "tentou-view: file:line: error: message" */
static int fail_v(const char *file, int line, const char *fmt, va_list ap)
{
    tn_error err;
    tn_error_set(&err, TN_ERR_IO, file, line, 0, "%s", "");
    vsnprintf(err.message, sizeof err.message, fmt, ap);
    return tnv_fail_error(&err);
}

int tnv_fail(const char *fmt, ...)
{
    va_list ap;
    int rc;
    va_start(ap, fmt);
    rc = fail_v(NULL, 0, fmt, ap);
    va_end(ap);
    return rc;
}

int tnv_fail_at(const char *file, int line, const char *fmt, ...)
{
    va_list ap;
    int rc;
    va_start(ap, fmt);
    rc = fail_v(file, line, fmt, ap);
    va_end(ap);
    return rc;
}

void tnv_read_rgb(int w, int h, unsigned char *rgb)
{
    size_t row = (size_t)w * 3;
    unsigned char *tmp;
    int y;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glFinish();
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    /* GL's first row is the bottom one; images start at the top */
    tmp = malloc(row);
    if (!tmp)
        return;
    for (y = 0; y < h / 2; y++) {
        memcpy(tmp, rgb + (size_t)y * row, row);
        memcpy(rgb + (size_t)y * row, rgb + (size_t)(h - 1 - y) * row, row);
        memcpy(rgb + (size_t)(h - 1 - y) * row, tmp, row);
    }
    free(tmp);
}

void tnv_gl_identity(char *renderer, size_t rn, char *version, size_t vn)
{
    const char *r = (const char *)glGetString(GL_RENDERER);
    const char *v = (const char *)glGetString(GL_VERSION);
    snprintf(renderer, rn, "%s", r ? r : "?");
    snprintf(version, vn, "%s", v ? v : "?");
}

void tnv_pin_llvmpipe(void)
{
    /* the same rasterizer everywhere gives the same pixels: golden images depend on it */
    const char *g = getenv("GALLIUM_DRIVER");
    if (!g || !*g)
        setenv("GALLIUM_DRIVER", "llvmpipe", 1);
}
