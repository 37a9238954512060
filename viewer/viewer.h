/* tentou-view: shared declarations of the viewer program (tnv_ prefix).
 *
 * The library's scene description (tentou/scene.h) says what to draw; draw.c draws it with
 * fixed-function OpenGL 1.x into whatever context is current; a back end (OSMesa offscreen or a
 * GLFW window) owns that context. Functions returning int give 0 on success and -1 after
 * printing one "tentou-view: file:line: error: message" line to stderr. */
#ifndef TENTOU_VIEWER_H
#define TENTOU_VIEWER_H

#include <stddef.h>

#include "tentou.h"

#define TNV_GLYPH_ADVANCE 6  /* font cell width in font pixels (5 columns + 1 gap) */
#define TNV_GLYPH_HEIGHT 7   /* font cell height in font pixels */
#define TNV_MAX_CAPTION 8    /* caption lines */
#define TNV_CAPTION_LEN 112  /* bytes of one caption line */
#define TNV_MAX_SIZE 8192    /* largest image edge (pixels) */

/* ---- errors, in the format of every tentou program ---- */
/* Prints "tentou-view: error: message" to stderr; returns -1. */
int tnv_fail(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
/* Prints "tentou-view: file:line: error: message" (line 0: none) to stderr; returns -1. */
int tnv_fail_at(const char *file, int line, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Prints a library error as "tentou-view: file:line:col: error: message"; returns -1. */
int tnv_fail_error(const tn_error *err);

typedef struct tnv_view tnv_view;
typedef struct tnv_options tnv_options;

/* ---- a trajectory with its model ---- */
typedef struct tnv_movie {
    tn_model model;                  /* the body the trajectory was recorded with */
    int nframe;                      /* frames, >= 1 */
    double *time;                    /* frame times (s), nframe, non-decreasing */
    double *q;                       /* poses, nframe x model.nq */
    double *peak;                    /* per-link peak floor force over the movie (N), nlink */
    double peak_max;                 /* largest entry of peak (N) */
    char path[512];                  /* the trajectory file */
    char body[512];                  /* header paths, "" when absent */
    char ranges[512];
    char scenario[512];
    tn_state *state;                 /* scratch for kinematics */
} tnv_movie;

/* Loads a trajectory file; model_path overrides the header's "# body:" (may be NULL). */
int tnv_movie_load(tnv_movie *mv, const char *path, const char *model_path);
/* Builds a movie of nframe poses in memory (q copied), for the demo and the DOF sheet. */
int tnv_movie_from_poses(tnv_movie *mv, const tn_model *m, const double *time, const double *q,
                         int nframe);
void tnv_movie_free(tnv_movie *mv);
/* The last frame whose time is <= t (0 before the first). */
int tnv_movie_frame_at(const tnv_movie *mv, double t);
/* Fills sc with frame f: boxes, floor, centre of mass and the estimated floor forces. */
int tnv_movie_scene(tnv_movie *mv, int f, tn_scene *sc);
/* Loads a body (a YAML path, or TNV_DEMO_MODEL) with an optional range table; relative paths
 * are also tried beside the file named_by (may be NULL). */
int tnv_model_load(tn_model *m, const char *body, const char *ranges, const char *named_by);
/* A camera framing every frame of the movie from (azimuth, elevation) in radians (azimuth NaN:
 * chosen to look across the direction of the fall), leaving the
 * top fraction reserve (0..0.5) of the image free for the caption. */
int tnv_movie_camera(tnv_movie *mv, double aspect, double azimuth, double elevation,
                     double reserve, tn_camera *cam);

/* The floor a movie is drawn on and its forces reconstructed with: the body file's (the
 * default floor) unless the options name a scenario (its floor) or give the floor's height,
 * stiffness or damping (over either). Recomputes the peaks. */
int tnv_movie_floor(tnv_movie *mv, const tnv_options *o);

/* Checks a trajectory t loaded from path for m: finite values, time in order, unit root
 * quaternions (normalized in place) and recorded link positions agreeing with m. */
int tnv_traj_verify(const char *path, const tn_model *m, tn_trajectory *t);

/* ---- floor forces reconstructed from poses ---- */
/* Adds to sc the normal floor force at each geometry point below the floor in frame f (a box's
 * corners, the lowest point of a sphere or of a capsule's end), from the movie's floor
 * (model.opt: height, stiffness, damping) and the point's speed between neighbouring frames. */
void tnv_contacts_estimate(tnv_movie *mv, int f, tn_scene *sc);
/* The normal floor force of frame f summed over the body (N): what its arrows add up to. */
double tnv_contacts_total(tnv_movie *mv, int f);
/* Fills mv->peak and mv->peak_max with each link's peak summed normal floor force. */
void tnv_contacts_peaks(tnv_movie *mv);

/* ---- the built-in demo body and fall (used until a body file is given) ---- */
#define TNV_DEMO_MODEL "builtin:demo"
/* Builds a 15-link humanoid with the C builder (1.70 m, 65 kg, boxes on every link). */
int tnv_demo_model(tn_model *m);
/* Writes a kinematic forward fall of the demo body (1.2 s at 100 Hz) as a trajectory file. */
int tnv_demo_write(const char *path);

/* ---- drawing ---- */
/* Round geometries' tessellation: rings from pole to equator of each half sphere, points
 * round a ring. At 32 points a ring, the largest gap between the drawn outline and the true
 * circle is r (1 - cos(pi / 32)) = 0.5 % of the radius: under a pixel for a sphere up to 200
 * pixels across, smooth at the viewer's and the filmstrips' sizes. */
#define TNV_ROUND_CAP 8                         /* ring steps of a half sphere */
#define TNV_ROUND_SLICES 32                     /* points round a ring */
#define TNV_ROUND_RINGS (2 * (TNV_ROUND_CAP + 1))
/* The surface of a sphere or capsule b (b->type) as rings x (slices + 1) world points and unit
 * outward normals (the last point of a ring repeats its first); -1 for any other type. */
int tnv_round_grid(const tn_scene_box *b, double p[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3],
                   double n[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3]);

struct tnv_view {
    int width, height;                          /* viewport (pixels) */
    tn_camera cam;                              /* the camera */
    int forces;                                 /* 1: draw contact-force arrows */
    double force_scale;                         /* arrow length per force (m/N) */
    int shadow;                                 /* 1: draw the planar shadow */
    int text_scale;                             /* font pixel size (1, 2, ...) */
    int ncaption;                               /* caption lines, top left */
    char caption[TNV_MAX_CAPTION][TNV_CAPTION_LEN];
    int nhelp;                                  /* help lines, top right (0 = none) */
    int legend;                                 /* key to the colours, top right: 0 none,
                                                   1 the sides', 2 the peak-force ramp */
    const char *const *help;
    double timeline;                            /* played fraction 0..1, < 0: no timeline */
};

/* A view of w x h pixels with the defaults: shadow and arrows on, text scale from the size. */
void tnv_view_init(tnv_view *v, int w, int h);
/* Appends a caption line (printf-style); silently drops lines past TNV_MAX_CAPTION. */
void tnv_view_caption(tnv_view *v, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
#define TNV_LEGEND_ROWS 5 /* rows of the colour key, for the band a camera keeps free */
/* The image fraction a caption of n lines takes at the top of view v. */
double tnv_caption_reserve(const tnv_view *v, int n);
/* Draws sc into the current GL context with fixed-function OpenGL 1.x. */
void tnv_draw(const tn_scene *sc, const tnv_view *v);
/* Width in pixels of s in the built-in font at scale. */
int tnv_text_width(const char *s, int scale);
/* Draws s with its lower-left corner at pixel (x, y), in the current 2-D pixel projection. */
void tnv_draw_text(const char *s, int x, int y, int scale);

/* ---- GL contexts ---- */
typedef struct tnv_context tnv_context;
typedef struct tnv_backend {
    const char *name;
    /* creates a context of w x h pixels (a window titled title, for a window back end) */
    int (*create)(tnv_context *c, int w, int h, const char *title);
    int (*make_current)(tnv_context *c);
    void (*present)(tnv_context *c);            /* swap buffers, or finish offscreen */
    void (*destroy)(tnv_context *c);
} tnv_backend;
struct tnv_context {
    const tnv_backend *ops;
    int width, height;
    void *impl;                                 /* the back end's own data */
};
extern const tnv_backend tnv_backend_osmesa; /* built where OSMesa is (TNV_HAVE_OSMESA) */
extern const tnv_backend tnv_backend_egl;    /* EGL surfaceless + pbuffer */
extern const tnv_backend tnv_backend_glfw;
/* Reads the current framebuffer into rgb (w x h x 3, top row first); call before present. */
void tnv_read_rgb(int w, int h, unsigned char *rgb);
/* GL_RENDERER and GL_VERSION of the current context, "?" when unknown. */
void tnv_gl_identity(char *renderer, size_t rn, char *version, size_t vn);
/* Pins Mesa's llvmpipe rasterizer unless GALLIUM_DRIVER is already set. */
void tnv_pin_llvmpipe(void);

/* ---- images ---- */
typedef struct tnv_image {
    int width, height;
    unsigned char *rgb;                         /* width x height x 3, top row first */
    char renderer[128];                         /* GL_RENDERER it was drawn with, "" if unknown */
    char version[128];                          /* GL_VERSION it was drawn with */
} tnv_image;
int tnv_image_alloc(tnv_image *img, int w, int h);
void tnv_image_free(tnv_image *img);
/* Writes img as an 8-bit RGB PNG with the renderer in text chunks, atomically (tn_atomic_*). */
int tnv_png_write(const char *path, const tnv_image *img);
/* Reads a PNG (any 8/16-bit gray/RGB/palette, alpha dropped) and its renderer text chunks. */
int tnv_png_read(const char *path, tnv_image *img);

/* ---- modes (each returns the program's exit status) ---- */
struct tnv_options {
    const char *trajectory;                     /* trajectory file, or NULL */
    const char *model;                          /* --model, or NULL */
    const char *ranges;                         /* --ranges (for --dof-sheet), or NULL */
    const char *outdir;                         /* -o DIR */
    const char *filmstrip;                      /* --filmstrip OUT.png */
    const char *video;                          /* --video OUT.mp4|.gif */
    const char *check;                          /* --check GOLDEN.png */
    const char *snapshot;                       /* --snapshot OUT.png */
    const char *dof_sheet;                      /* --dof-sheet OUT.png */
    const char *backend;                        /* --backend osmesa|egl|glfw; NULL: the default */
    int width, height;                          /* --size */
    double fps;                                 /* --fps */
    double every_ms;                            /* --every */
    double time;                                /* --time */
    int tolerance;                              /* --tolerance (pixels), -1 = automatic */
    int forces;                                 /* arrows on */
    int peaks;                                  /* colour by peak force */
    double azimuth, elevation;                  /* camera direction (rad) */
    int frames;                                 /* window: close after this many, 0 = never */
    int offscreen;                              /* --offscreen */
    const char *scenario;                       /* --scenario: the floor's file, or NULL */
    double floor_height;                        /* --floor-height (m), when floor_given & 1 */
    double floor_stiffness;                     /* --floor-stiffness (N/m), ... & 2 */
    double floor_damping;                       /* --floor-damping (N s/m), ... & 4 */
    int floor_given;                            /* which of the three were given */
};

int tnv_run_offscreen(const tnv_options *o);
int tnv_run_window(const tnv_options *o);
/* Renders movie frame f with view v into img using the current context. */
int tnv_render(tnv_movie *mv, int f, tnv_view *v, int peaks, tnv_image *img);
/* Fills the caption lines of v for frame f (body, scenario, ranges, time). */
void tnv_caption_frame(const tnv_movie *mv, int f, tnv_view *v);

#endif
