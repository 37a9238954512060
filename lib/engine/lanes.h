/* Lanes: TNL_W episodes of one scenario stepped side by side, one per SIMD lane -- what the
 * GA's evaluations run on (lib/evolve/fitness.c).
 *
 * Every lane performs exactly the floating-point operations of the scalar path (kinematics.c,
 * dynamics.c, forces.c, passive.c, contact.c, integrate.c, episode.c), in the same order, on
 * its own numbers: branches become masks, both sides computed and one selected. So a lane's
 * damage is bit-identical to tn_episode_run's for the same genome, whatever its neighbours
 * (test/test_lanes.c holds them to that). Change one path, change the other.
 *
 * Built with GCC's vector extensions for x86-64, the lanes' files compiled for AVX2 and used
 * only when the processor has it (tni_lanes_supported); elsewhere the scalar path runs. The
 * state is structure-of-arrays: every number is a vector of TNL_W lanes. Names: tni_lanes_*
 * is what fitness.c calls; tnl_* are the lane twins of the tni_* helpers of the scalar path. */
#ifndef TENTOU_LANES_H
#define TENTOU_LANES_H

#include <math.h>
#include <string.h>

#include "tentou/scenario.h"
#include "trig.h"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define TNI_LANES 1
#else
#define TNI_LANES 0
#endif
#define TNI_LANES_WIDTH 4 /* episodes side by side: four doubles in an AVX2 register */

/* Can the lanes run scenario sc on this processor? (rk4, a floating root, a settled start;
 * defined in fitness.c, which is not compiled for AVX2) */
int tni_lanes_supported(const tn_scenario *sc);

typedef struct tnl_state tnl_state;

/* Where a lane's genomes come from and its damages go (the GA's queue, through fitness.c). */
typedef struct tnl_source {
    int (*take)(void *user, double *genes); /* next genome into genes: its ticket, -1 if none */
    void (*put)(void *user, int ticket, double damage); /* +inf when the episode failed */
    void *user;
} tnl_source;

/* A lane state, 32-byte aligned (tni_lanes_free); NULL when out of memory. */
tnl_state *tni_lanes_new(void);
void tni_lanes_free(tnl_state *s);
/* Runs the episode of every genome src gives, TNL_W at a time, refilling a lane as soon as
 * its episode ends. */
void tni_lanes_run(const tn_scenario *sc, tnl_state *s, const tnl_source *src);

#if TNI_LANES && defined(TNI_LANES_IMPL)
/* Everything below is for the lanes' own files (which define TNI_LANES_IMPL), compiled for
 * AVX2 from here on; nothing of it may run before tni_lanes_supported said yes. */
#pragma GCC target("avx2")
/* zeroing and copying loops stay loops of vector stores: as memset/memcpy calls they become
 * `rep stos`/`rep movs`, slow at these sizes */
#pragma GCC optimize("no-tree-loop-distribute-patterns")

#define TNL_W TNI_LANES_WIDTH
typedef double tnl_v __attribute__((vector_size(TNL_W * sizeof(double))));
typedef long long tnl_m __attribute__((vector_size(TNL_W * sizeof(long long))));

struct tnl_state {
    tnl_v time, step_start;
    tnl_v q[TN_MAX_NQ], v[TN_MAX_NV], qacc[TN_MAX_NV], qfrc[TN_MAX_NV];
    tnl_v q0[TN_MAX_NQ], v0[TN_MAX_NV], kq[TN_MAX_NQ]; /* the stages' v rate is qacc */
    tnl_v sq[TN_MAX_NQ], sv[TN_MAX_NV];
    tnl_v xfrc[TN_MAX_LINKS][6];
    /* the genome's part of the control */
    tnl_v kp[TN_MAX_DOFS], target[TN_MAX_DOFS];
    /* floor: anchors carried between steps, the end state's corner positions and forces */
    tnl_v anchor[TN_MAX_LINKS][TN_BOX_CORNERS][2];
    tnl_m stuck[TN_MAX_LINKS][TN_BOX_CORNERS];
    tnl_v corner_xy[TN_MAX_LINKS][TN_BOX_CORNERS][2];
    tnl_v corner_fz[TN_MAX_LINKS][TN_BOX_CORNERS];
    tnl_v floor_fz[TN_MAX_LINKS];
    /* kinematics of the bodies */
    tnl_v cs[TN_MAX_BODIES][2], R[TN_MAX_BODIES][9], p[TN_MAX_BODIES][3];
    tnl_v vel[TN_MAX_BODIES][6], c[TN_MAX_BODIES][6];
    /* ABA */
    tnl_v IA[TN_MAX_BODIES][21], pA[TN_MAX_BODIES][6], U[TN_MAX_BODIES][6];
    tnl_v D[TN_MAX_BODIES], u[TN_MAX_BODIES], acc[TN_MAX_BODIES][6], fext[TN_MAX_BODIES][6];
    /* the episode of each lane */
    tnl_v peak[TN_MAX_LINKS], still;
    long steps[TNL_W];
    int ticket[TNL_W];  /* -1: idle */
};

/* ---- lane algebra: the scalar helpers of spatial.h, term for term ---- */
#define TNL_INLINE static inline __attribute__((always_inline))

TNL_INLINE tnl_v tnl_all(double x)
{
    tnl_v r;
    int i;
    for (i = 0; i < TNL_W; i++)
        r[i] = x;
    return r;
}

/* a constant 3-vector (the model's) in every lane */
TNL_INLINE void tnl_all3(const double x[3], tnl_v out[3])
{
    out[0] = tnl_all(x[0]);
    out[1] = tnl_all(x[1]);
    out[2] = tnl_all(x[2]);
}

TNL_INLINE tnl_v tnl_sel(tnl_m mask, tnl_v yes, tnl_v no)
{
    return (tnl_v)(((tnl_m)yes & mask) | ((tnl_m)no & ~mask));
}

TNL_INLINE tnl_v tnl_fabs(tnl_v x)
{
    tnl_m sign = (tnl_m)tnl_all(-0.0);
    return (tnl_v)((tnl_m)x & ~sign);
}

TNL_INLINE tnl_v tnl_sqrt(tnl_v x)
{
    return __builtin_ia32_sqrtpd256(x); /* correctly rounded, as sqrt() */
}

/* n lane vectors set to zero, or copied */
TNL_INLINE void tnl_zero(tnl_v *x, int n)
{
    int i;
    for (i = 0; i < n; i++)
        x[i] = tnl_all(0.0);
}

TNL_INLINE void tnl_copy(tnl_v *to, const tnl_v *from, int n)
{
    int i;
    for (i = 0; i < n; i++)
        to[i] = from[i];
}

TNL_INLINE int tnl_any(tnl_m m)
{
    long long any = 0;
    int i;
    for (i = 0; i < TNL_W; i++)
        any |= m[i];
    return any != 0;
}

TNL_INLINE void tnl_cross(const tnl_v a[3], const tnl_v b[3], tnl_v out[3])
{
    tnl_v x = a[1] * b[2] - a[2] * b[1];
    tnl_v y = a[2] * b[0] - a[0] * b[2];
    tnl_v z = a[0] * b[1] - a[1] * b[0];
    out[0] = x; out[1] = y; out[2] = z;
}

TNL_INLINE void tnl_mat_vec(const tnl_v M[9], const tnl_v v[3], tnl_v out[3])
{
    tnl_v x = M[0] * v[0] + M[1] * v[1] + M[2] * v[2];
    tnl_v y = M[3] * v[0] + M[4] * v[1] + M[5] * v[2];
    tnl_v z = M[6] * v[0] + M[7] * v[1] + M[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

TNL_INLINE void tnl_mat_t_vec(const tnl_v M[9], const tnl_v v[3], tnl_v out[3])
{
    tnl_v x = M[0] * v[0] + M[3] * v[1] + M[6] * v[2];
    tnl_v y = M[1] * v[0] + M[4] * v[1] + M[7] * v[2];
    tnl_v z = M[2] * v[0] + M[5] * v[1] + M[8] * v[2];
    out[0] = x; out[1] = y; out[2] = z;
}

TNL_INLINE void tnl_quat_to_mat(const tnl_v q[4], tnl_v R[9])
{
    tnl_v n = tnl_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    tnl_v w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z);     R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);     R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);     R[7] = 2 * (y * z + w * x);     R[8] = 1 - 2 * (x * x + y * y);
}

/* rotation of v by +angle about axis k */
TNL_INLINE void tnl_rot_axis(int k, tnl_v c, tnl_v s, const tnl_v v[3], tnl_v out[3])
{
    int i = (k + 1) % 3, j = (k + 2) % 3;
    tnl_v vi = v[i], vj = v[j];
    out[k] = v[k];
    out[i] = c * vi - s * vj;
    out[j] = s * vi + c * vj;
}

/* tni_sincos of trig.h, lane by lane the same operations; libm for lanes out of its range */
TNL_INLINE void tnl_sincos(tnl_v x, tnl_v *sine, tnl_v *cosine)
{
    tnl_v t, n, r, z, sr, cr, s, c;
    tnl_m q, swap, tiny, in_range = (tnl_m)(tnl_fabs(x) <= TNI_TRIG_RANGE);
    int i;
    if (!tnl_any(~(tnl_m)(tnl_fabs(x) < TNI_TRIG_NEAR))) { /* as trig.h: r = x exactly */
        r = x;
        q = (tnl_m){0};
    } else {
        t = x * TNI_TWO_OVER_PI + TNI_ROUND_SHIFT;
        n = t - TNI_ROUND_SHIFT;
        q = (tnl_m)t & 3;
        r = TNI_TRIG_REMAINDER(x, n);
    }
    z = r * r;
    sr = TNI_SIN(r, z);
    cr = TNI_COS(z);
    /* quadrant 0: (sr, cr); 1: (cr, -sr); 2: (-sr, -cr); 3: (-cr, sr) */
    swap = (tnl_m)((q & 1) != 0);
    s = tnl_sel(swap, cr, sr);
    c = tnl_sel(swap, sr, cr);
    s = tnl_sel((tnl_m)((q & 2) != 0), -s, s);
    c = tnl_sel((tnl_m)(((q + 1) & 2) != 0), -c, c);
    tiny = (tnl_m)(tnl_fabs(x) < TNI_TRIG_TINY);
    s = tnl_sel(tiny, x, s);
    c = tnl_sel(tiny, tnl_all(1.0), c);
    if (tnl_any(~in_range))
        for (i = 0; i < TNL_W; i++)
            if (!in_range[i]) {
                s[i] = sin(x[i]);
                c[i] = cos(x[i]);
            }
    *sine = s;
    *cosine = c;
}

/* The stages of a lane evaluation, shared between the lanes' files: kinematics and ABA
 * (lanes_dynamics.c) ... */
void tnl_kinematics(const tn_model *m, tnl_state *s);
void tnl_aba(const tn_model *m, tnl_state *s);
/* ... the forces of one evaluation into s->qfrc, s->xfrc (lanes_forces.c) ... */
void tnl_forces(const tn_scenario *sc, tnl_state *s);
/* the end state's floor forces, then the anchors moved (tn_contact_forces + commit) */
void tnl_contact_end(const tn_model *m, tnl_state *s);
#endif

#endif
