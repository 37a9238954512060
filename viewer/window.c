/* The interactive window: play, pause, step, scrub, speed, orbit/zoom/pan, follow the pelvis,
 * toggle arrows, shadow and peak colours, with the key help on screen. */
#include "viewer.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <GLFW/glfw3.h>

/* short lines: the help shares the top band with the caption, clear of the body */
static const char *const help_lines[] = {
    "space    play/pause",
    "<- ->    step  home/end",
    "up/down  speed x2, /2",
    "drag bar to scrub",
    "mouse    orbit pan zoom",
    "f follow  c arrows",
    "s shadow  p peak colour",
    "r reset view   q quit",
    "h  colour key / help",
};
#define NHELP ((int)(sizeof help_lines / sizeof help_lines[0]))

typedef struct app {
    tnv_movie mv;
    tnv_view v;
    tn_camera home;      /* the framing camera, for reset */
    double t;            /* movie time (s) */
    double speed;        /* playback rate */
    int playing, follow, peaks, help, scrubbing;
    int dragging;        /* 0 none, 1 orbit, 2 pan */
    double mx, my;       /* last cursor position (window pixels) */
    double fb_scale;     /* framebuffer pixels per window pixel */
} app;

static double t_first(const app *a) { return a->mv.time[0]; }
static double t_last(const app *a) { return a->mv.time[a->mv.nframe - 1]; }

static void step_frame(app *a, int d)
{
    int f = tnv_movie_frame_at(&a->mv, a->t) + d;
    if (f < 0)
        f = 0;
    if (f >= a->mv.nframe)
        f = a->mv.nframe - 1;
    a->t = a->mv.time[f];
    a->playing = 0;
}

static void on_key(GLFWwindow *w, int key, int scancode, int action, int mods)
{
    app *a = glfwGetWindowUserPointer(w);
    (void)scancode;
    (void)mods;
    if (action != GLFW_PRESS && action != GLFW_REPEAT)
        return;
    switch (key) {
    case GLFW_KEY_SPACE:
        if (!a->playing && a->t >= t_last(a))
            a->t = t_first(a); /* play again from the start */
        a->playing = !a->playing;
        break;
    case GLFW_KEY_RIGHT: step_frame(a, 1); break;
    case GLFW_KEY_LEFT: step_frame(a, -1); break;
    case GLFW_KEY_HOME: a->t = t_first(a); break;
    case GLFW_KEY_END: a->t = t_last(a); a->playing = 0; break;
    case GLFW_KEY_UP: if (a->speed < 16) a->speed *= 2; break;
    case GLFW_KEY_DOWN: if (a->speed > 1.0 / 64) a->speed /= 2; break;
    case GLFW_KEY_F: a->follow = !a->follow; break;
    case GLFW_KEY_C: a->v.forces = !a->v.forces; break;
    case GLFW_KEY_S: a->v.shadow = !a->v.shadow; break;
    case GLFW_KEY_P: a->peaks = !a->peaks; break;
    case GLFW_KEY_H: a->help = !a->help; break;
    case GLFW_KEY_R: a->v.cam = a->home; a->follow = 0; break;
    case GLFW_KEY_Q:
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(w, 1); break;
    default: break;
    }
}

/* the scrub bar's height in window pixels, as draw.c lays it out */
static double bar_height(const app *a)
{
    return (6 * a->v.text_scale + 4 * a->v.text_scale) / a->fb_scale;
}

static void scrub_to(app *a, double x)
{
    int ww, wh;
    double u;
    glfwGetWindowSize(glfwGetCurrentContext(), &ww, &wh);
    u = ww > 0 ? x / ww : 0;
    if (u < 0) u = 0;
    if (u > 1) u = 1;
    a->t = t_first(a) + u * (t_last(a) - t_first(a));
    a->playing = 0;
}

static void on_button(GLFWwindow *w, int button, int action, int mods)
{
    app *a = glfwGetWindowUserPointer(w);
    int ww, wh;
    (void)mods;
    glfwGetCursorPos(w, &a->mx, &a->my);
    glfwGetWindowSize(w, &ww, &wh);
    if (action == GLFW_RELEASE) {
        a->dragging = 0;
        a->scrubbing = 0;
        return;
    }
    if (button == GLFW_MOUSE_BUTTON_LEFT && a->my >= wh - bar_height(a)) {
        a->scrubbing = 1;
        scrub_to(a, a->mx);
    } else if (button == GLFW_MOUSE_BUTTON_LEFT) {
        a->dragging = 1;
    } else if (button == GLFW_MOUSE_BUTTON_RIGHT || button == GLFW_MOUSE_BUTTON_MIDDLE) {
        a->dragging = 2;
    }
}

static void on_cursor(GLFWwindow *w, double x, double y)
{
    app *a = glfwGetWindowUserPointer(w);
    double dx = x - a->mx, dy = y - a->my;
    tn_camera *c = &a->v.cam;
    (void)w;
    a->mx = x;
    a->my = y;
    if (a->scrubbing) {
        scrub_to(a, x);
    } else if (a->dragging == 1) {
        c->azimuth -= dx * 0.008;
        c->elevation += dy * 0.008;
        if (c->elevation > 1.5) c->elevation = 1.5;
        if (c->elevation < -0.2) c->elevation = -0.2;
    } else if (a->dragging == 2) {
        /* move the target in the view plane, by the size a pixel has at the target */
        double k = 2 * c->distance * tan(0.5 * c->fovy) / (a->v.height / a->fb_scale);
        double r[2] = {-sin(c->azimuth), cos(c->azimuth)};
        c->target[0] -= k * dx * r[0];
        c->target[1] -= k * dx * r[1];
        c->target[2] += k * dy * cos(c->elevation);
    }
}

static void on_scroll(GLFWwindow *w, double dx, double dy)
{
    app *a = glfwGetWindowUserPointer(w);
    (void)dx;
    a->v.cam.distance *= pow(0.9, dy);
    if (a->v.cam.distance < 0.2)
        a->v.cam.distance = 0.2;
}

int tnv_run_window(const tnv_options *o)
{
    app *a = calloc(1, sizeof *a);
    tnv_context ctx;
    double last;
    int ww, wh, drawn = 0;
    if (!a)
        return tnv_fail("out of memory"), 1;
    if (tnv_movie_load(&a->mv, o->trajectory, o->model) || tnv_movie_floor(&a->mv, o)) {
        tnv_movie_free(&a->mv);
        free(a);
        return 1;
    }
    memset(&ctx, 0, sizeof ctx);
    if (tnv_backend_glfw.create(&ctx, o->width, o->height, "tentou-view")) {
        tnv_movie_free(&a->mv);
        free(a);
        return 1;
    }
    tnv_view_init(&a->v, ctx.width, ctx.height);
    a->v.forces = o->forces;
    /* the top band holds the caption (5 lines) and, beside it, the help or the colour key
     * (h switches): the body stays below both */
    if (tnv_movie_camera(&a->mv, (double)ctx.width / ctx.height, o->azimuth, o->elevation,
                         tnv_caption_reserve(&a->v, NHELP), &a->v.cam)) {
        ctx.ops->destroy(&ctx);
        tnv_movie_free(&a->mv);
        free(a);
        return 1;
    }
    a->home = a->v.cam;
    a->t = t_first(a);
    a->speed = 1;
    a->playing = 1;
    a->help = 1;
    a->peaks = o->peaks;
    glfwSetWindowUserPointer((GLFWwindow *)ctx.impl, a);
    glfwSetKeyCallback((GLFWwindow *)ctx.impl, on_key);
    glfwSetMouseButtonCallback((GLFWwindow *)ctx.impl, on_button);
    glfwSetCursorPosCallback((GLFWwindow *)ctx.impl, on_cursor);
    glfwSetScrollCallback((GLFWwindow *)ctx.impl, on_scroll);
    last = glfwGetTime();
    while (!glfwWindowShouldClose((GLFWwindow *)ctx.impl)) {
        double now = glfwGetTime(), span = t_last(a) - t_first(a);
        int f;
        glfwPollEvents();
        if (a->playing) {
            a->t += (now - last) * a->speed;
            if (a->t >= t_last(a)) {
                a->t = t_last(a);
                a->playing = 0;
            }
        }
        last = now;
        f = tnv_movie_frame_at(&a->mv, a->t);
        glfwGetFramebufferSize((GLFWwindow *)ctx.impl, &a->v.width, &a->v.height);
        glfwGetWindowSize((GLFWwindow *)ctx.impl, &ww, &wh);
        a->fb_scale = ww > 0 ? (double)a->v.width / ww : 1;
        if (a->v.width < 1 || a->v.height < 1) {
            glfwWaitEvents(); /* minimized */
            continue;
        }
        if (a->follow) {
            const double *p = a->mv.q + (size_t)f * a->mv.model.nq;
            a->v.cam.target[0] = p[0];
            a->v.cam.target[1] = p[1];
        }
        tnv_caption_frame(&a->mv, f, &a->v);
        tnv_view_caption(&a->v, "%s  speed x%g%s%s", a->playing ? "playing" : "paused",
                         a->speed, a->follow ? "  follow" : "", a->peaks ? "  peak colours" : "");
        a->v.help = help_lines;
        a->v.nhelp = a->help ? NHELP : 0;
        a->v.legend = a->help ? 0 : a->peaks ? 2 : 1;
        a->v.timeline = span > 0 ? (a->t - t_first(a)) / span : 1;
        if (tnv_render(&a->mv, f, &a->v, a->peaks, NULL))
            break;
        ctx.ops->present(&ctx);
        if (o->frames > 0 && ++drawn >= o->frames)
            break;
    }
    ctx.ops->destroy(&ctx);
    tnv_movie_free(&a->mv);
    free(a);
    return 0;
}
