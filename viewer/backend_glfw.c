/* The window back end: a GLFW window with a double-buffered OpenGL 1.x context. */
#include "viewer.h"

#include <stdio.h>
#include <stdlib.h>

#include <GLFW/glfw3.h>

static void glfw_error(int code, const char *msg)
{
    tnv_fail("GLFW error %d: %s", code, msg);
}

static int glfw_make_current(tnv_context *c)
{
    glfwMakeContextCurrent((GLFWwindow *)c->impl);
    return 0;
}

static void glfw_destroy(tnv_context *c)
{
    if (c->impl)
        glfwDestroyWindow((GLFWwindow *)c->impl);
    c->impl = NULL;
    glfwTerminate();
}

static int glfw_create(tnv_context *c, int w, int h, const char *title)
{
    GLFWwindow *win;
    tnv_pin_llvmpipe();
    c->ops = &tnv_backend_glfw;
    c->width = w;
    c->height = h;
    c->impl = NULL;
    glfwSetErrorCallback(glfw_error);
    if (!glfwInit())
        return tnv_fail("cannot open a window: no display (is DISPLAY set? try --offscreen, "
                        "or run under xvfb-run)");
    /* the same buffers as the offscreen context, so both render the same pixels */
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 1);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    glfwWindowHint(GLFW_STENCIL_BITS, 8);
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    win = glfwCreateWindow(w, h, title, NULL, NULL);
    if (!win) {
        glfwTerminate();
        return tnv_fail("GLFW could not create a %dx%d OpenGL window", w, h);
    }
    c->impl = win;
    glfwMakeContextCurrent(win);
    glfwSwapInterval(1);
    /* a window manager may hand back another size: draw what we got */
    glfwGetFramebufferSize(win, &c->width, &c->height);
    return 0;
}

static void glfw_present(tnv_context *c)
{
    glfwSwapBuffers((GLFWwindow *)c->impl);
}

const tnv_backend tnv_backend_glfw = {"glfw", glfw_create, glfw_make_current, glfw_present,
                                      glfw_destroy};
