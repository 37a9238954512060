/* The offscreen back end: an OSMesa context rendering into memory, no display needed. */
#include "viewer.h"

#include <stdlib.h>

#include <GL/osmesa.h>

typedef struct osmesa_impl {
    OSMesaContext ctx;
    unsigned char *buffer; /* w x h RGBA, owned */
} osmesa_impl;

static int osmesa_make_current(tnv_context *c)
{
    osmesa_impl *o = c->impl;
    if (!OSMesaMakeCurrent(o->ctx, o->buffer, GL_UNSIGNED_BYTE, c->width, c->height))
        return tnv_fail("OSMesa could not make its context current");
    return 0;
}

static void osmesa_destroy(tnv_context *c)
{
    osmesa_impl *o = c->impl;
    if (!o)
        return;
    if (o->ctx)
        OSMesaDestroyContext(o->ctx);
    free(o->buffer);
    free(o);
    c->impl = NULL;
}

static int osmesa_create(tnv_context *c, int w, int h, const char *title)
{
    osmesa_impl *o;
    (void)title;
    tnv_pin_llvmpipe();
    c->ops = &tnv_backend_osmesa;
    c->width = w;
    c->height = h;
    o = calloc(1, sizeof *o);
    c->impl = o;
    if (!o || !(o->buffer = malloc((size_t)w * (size_t)h * 4))) {
        osmesa_destroy(c);
        return tnv_fail("out of memory for a %dx%d offscreen buffer", w, h);
    }
    /* RGBA, 24-bit depth, 8-bit stencil (the shadow needs it), no accumulation buffer */
    o->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!o->ctx) {
        osmesa_destroy(c);
        return tnv_fail("OSMesa could not create a context (is Mesa's OSMesa installed?)");
    }
    if (osmesa_make_current(c)) {
        osmesa_destroy(c);
        return -1;
    }
    return 0;
}

static void osmesa_present(tnv_context *c)
{
    (void)c;
    glFinish();
}

const tnv_backend tnv_backend_osmesa = {"osmesa", osmesa_create, osmesa_make_current,
                                        osmesa_present, osmesa_destroy};
