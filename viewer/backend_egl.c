/* The EGL back end: offscreen rendering without OSMesa (which Mesa dropped in release 25.1),
 * through EGL's surfaceless platform (EGL_MESA_platform_surfaceless) and a pbuffer, with a
 * desktop OpenGL context for the fixed-function drawing; Mesa's llvmpipe rasterizes it, so the
 * pixels are those OSMesa gives on the same llvmpipe. */
#include "viewer.h"

#include <stdlib.h>
#include <string.h>

#include <EGL/egl.h>
#include <GL/gl.h>
#include <EGL/eglext.h>

typedef struct egl_impl {
    EGLDisplay dpy;
    EGLSurface surface;
    EGLContext ctx;
} egl_impl;

static int egl_make_current(tnv_context *c)
{
    egl_impl *e = c->impl;
    if (!eglMakeCurrent(e->dpy, e->surface, e->surface, e->ctx))
        return tnv_fail("EGL could not make its context current (error 0x%x)", eglGetError());
    return 0;
}

static void egl_destroy(tnv_context *c)
{
    egl_impl *e = c->impl;
    if (!e)
        return;
    if (e->dpy != EGL_NO_DISPLAY) {
        eglMakeCurrent(e->dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (e->ctx != EGL_NO_CONTEXT)
            eglDestroyContext(e->dpy, e->ctx);
        if (e->surface != EGL_NO_SURFACE)
            eglDestroySurface(e->dpy, e->surface);
        eglTerminate(e->dpy);
    }
    free(e);
    c->impl = NULL;
}

/* the surfaceless display (EGL 1.5's platform displays): no window system, no GPU needed */
static EGLDisplay surfaceless_display(void)
{
    const char *ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!ext || !strstr(ext, "EGL_MESA_platform_surfaceless"))
        return EGL_NO_DISPLAY;
    return eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
}

static int egl_create(tnv_context *c, int w, int h, const char *title)
{
    /* RGBA, 24-bit depth, 8-bit stencil (the shadow needs it), as the OSMesa back end */
    static const EGLint config_attr[] = {
        EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
        EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
        EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8, EGL_NONE};
    EGLint surface_attr[] = {EGL_WIDTH, 0, EGL_HEIGHT, 0, EGL_NONE};
    EGLConfig config;
    EGLint n = 0;
    egl_impl *e;
    (void)title;
    tnv_pin_llvmpipe();
    c->ops = &tnv_backend_egl;
    c->width = w;
    c->height = h;
    if (!(e = calloc(1, sizeof *e)))
        return tnv_fail("out of memory");
    c->impl = e;
    e->surface = EGL_NO_SURFACE;
    e->ctx = EGL_NO_CONTEXT;
    e->dpy = surfaceless_display();
    if (e->dpy == EGL_NO_DISPLAY || !eglInitialize(e->dpy, NULL, NULL)) {
        e->dpy = EGL_NO_DISPLAY;
        egl_destroy(c);
        return tnv_fail("EGL has no surfaceless display (is Mesa's libegl-mesa0 installed?)");
    }
    surface_attr[1] = w;
    surface_attr[3] = h;
    if (!eglBindAPI(EGL_OPENGL_API) ||
        !eglChooseConfig(e->dpy, config_attr, &config, 1, &n) || n < 1 ||
        (e->surface = eglCreatePbufferSurface(e->dpy, config, surface_attr)) == EGL_NO_SURFACE ||
        (e->ctx = eglCreateContext(e->dpy, config, EGL_NO_CONTEXT, NULL)) == EGL_NO_CONTEXT) {
        EGLint err = eglGetError();
        egl_destroy(c);
        return tnv_fail("EGL could not make a %dx%d OpenGL pbuffer (error 0x%x)", w, h, err);
    }
    if (egl_make_current(c)) {
        egl_destroy(c);
        return -1;
    }
    return 0;
}

static void egl_present(tnv_context *c)
{
    (void)c;
    glFinish();
}

const tnv_backend tnv_backend_egl = {"egl", egl_create, egl_make_current, egl_present,
                                     egl_destroy};
