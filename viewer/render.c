/* One frame of a movie into an image, and the caption that goes with it. */
#include "viewer.h"

#include <stdlib.h>
#include <string.h>

/* the last path component without its extension, for short captions */
static void stem(const char *path, char *out, size_t n)
{
    const char *b = strrchr(path, '/'), *colon = strchr(path, ':');
    size_t len;
    b = b ? b + 1 : colon ? colon + 1 : path;
    len = strlen(b);
    if (len > 5 && !strcmp(b + len - 5, ".yaml"))
        len -= 5;
    if (len >= n)
        len = n - 1;
    memcpy(out, b, len);
    out[len] = 0;
}

void tnv_caption_frame(const tnv_movie *mv, int f, tnv_view *v)
{
    char sc[64], rg[64];
    stem(mv->scenario, sc, sizeof sc);
    stem(mv->ranges, rg, sizeof rg);
    v->ncaption = 0;
    tnv_view_caption(v, "t = %.3f s  %d/%d", mv->time[f], f + 1, mv->nframe);
    tnv_view_caption(v, "scenario: %s", sc[0] ? sc : "-");
    tnv_view_caption(v, "ranges: %s", rg[0] ? rg : "body defaults");
    tnv_view_caption(v, "body: %s", mv->model.name);
}

int tnv_render(tnv_movie *mv, int f, tnv_view *v, int peaks, tnv_image *img)
{
    tn_scene *sc = malloc(sizeof *sc);
    if (!sc)
        return tnv_fail("out of memory");
    if (tnv_movie_scene(mv, f, sc)) {
        free(sc);
        return -1;
    }
    if (peaks)
        tn_scene_color_by_value(sc, mv->peak, mv->peak_max);
    tnv_draw(sc, v);
    free(sc);
    if (img) {
        tnv_read_rgb(v->width, v->height, img->rgb);
        tnv_gl_identity(img->renderer, sizeof img->renderer, img->version, sizeof img->version);
    }
    return 0;
}
