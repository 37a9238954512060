/* The virtual IMU (see tentou/imu.h): specific force and angular velocity in sensor axes. */
#include "tentou/imu.h"
#include "base/format.h"
#include "engine/spatial.h"
#include "sim.h"

#include <stdlib.h>

void tn_imu_mounting(double roll, double pitch, double yaw, double rot[9])
{
    double cr = cos(roll), sr = sin(roll), cp = cos(pitch), sp = sin(pitch);
    double cy = cos(yaw), sy = sin(yaw);
    rot[0] = cy * cp; rot[1] = cy * sp * sr - sy * cr; rot[2] = cy * sp * cr + sy * sr;
    rot[3] = sy * cp; rot[4] = sy * sp * sr + cy * cr; rot[5] = sy * sp * cr - cy * sr;
    rot[6] = -sp;     rot[7] = cp * sr;                rot[8] = cp * cr;
}

tn_status tn_imu_init(tn_imu *imu, const tn_model *m, const tn_imu_config *cfg, double duration,
                      tn_error *err)
{
    int i;
    memset(imu, 0, sizeof *imu);
    if (cfg->nsite < 1 || cfg->nsite > TN_IMU_MAX_SITES)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "an IMU needs 1 to %d sites, not %d",
                            TN_IMU_MAX_SITES, cfg->nsite);
    if (!(cfg->rate > 0) || cfg->rate * m->opt.timestep > 1.0 + 1e-9)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0,
                            "IMU rate %g Hz must be positive and at most the physics rate %g Hz",
                            cfg->rate, 1.0 / m->opt.timestep);
    if (!(duration > 0) || duration * cfg->rate > 1e7)
        return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "IMU duration %g s out of range",
                            duration);
    for (i = 0; i < cfg->nsite; i++)
        if (cfg->site[i].link < 0 || cfg->site[i].link >= m->nlink)
            return tn_error_set(err, TN_ERR_ARG, NULL, 0, 0, "IMU site '%s' names no link",
                                cfg->site[i].name);
    imu->cfg = *cfg;
    imu->max_samples = (long)(duration * cfg->rate) + 2;
    imu->sample = calloc((size_t)imu->max_samples * (size_t)cfg->nsite * TN_IMU_CHANNELS,
                         sizeof(double));
    if (!imu->sample)
        return tn_error_set(err, TN_ERR_NOMEM, NULL, 0, 0, "out of memory for the IMU samples");
    return TN_OK;
}

double *tn_imu_at(const tn_imu *imu, long k, int i)
{
    return imu->sample + ((size_t)k * (size_t)imu->cfg.nsite + (size_t)i) * TN_IMU_CHANNELS;
}

void tn_imu_free(tn_imu *imu)
{
    free(imu->sample);
    imu->sample = NULL;
    imu->max_samples = imu->nsample = 0;
}

/* site i's reading at s: specific force from the velocity change since the previous state
 * (gravity taken out), angular velocity, both in sensor axes; its point velocity into vel */
static void read_site(const tn_imu *imu, const tn_model *m, const tn_state *s, int i,
                      double out[TN_IMU_CHANNELS], double vel[3])
{
    const tn_imu_site *site = &imu->cfg.site[i];
    double R[9], p[3], f[3];
    int k;
    tn_point_world(m, s, site->link, site->offset, p);
    tn_point_velocity(m, s, site->link, p, vel);
    tni_mat_mul(s->link_rot[site->link], site->rot, R); /* sensor to world */
    if (imu->steps == 0) { /* the start: no step yet; read it as at rest */
        for (k = 0; k < 3; k++)
            f[k] = -m->opt.gravity[k];
    } else {
        double h = s->time - imu->prev_time;
        for (k = 0; k < 3; k++)
            f[k] = (vel[k] - imu->prev_vel[i][k]) / h - m->opt.gravity[k];
    }
    /* world to sensor: R^T */
    for (k = 0; k < 3; k++) {
        out[k] = R[k] * f[0] + R[3 + k] * f[1] + R[6 + k] * f[2];
        out[3 + k] = R[k] * s->link_vel[site->link][3] + R[3 + k] * s->link_vel[site->link][4] +
                     R[6 + k] * s->link_vel[site->link][5];
    }
}

uint64_t tni_imu_reads(const tn_imu *imu)
{
    uint64_t links = 0;
    int i;
    for (i = 0; i < imu->cfg.nsite; i++)
        links |= (uint64_t)1 << imu->cfg.site[i].link;
    return links;
}

void tn_imu_record(tn_imu *imu, const tn_model *m, const tn_state *s)
{
    double now[TN_IMU_MAX_SITES][TN_IMU_CHANNELS], vel[TN_IMU_MAX_SITES][3];
    double period = 1.0 / imu->cfg.rate;
    int i, c;
    for (i = 0; i < imu->cfg.nsite; i++)
        read_site(imu, m, s, i, now[i], vel[i]);
    if (imu->steps > 0) {
        /* every sample instant in (prev_time, time]: interpolate between the two readings */
        double h = s->time - imu->prev_time;
        for (;;) {
            double t = (double)(imu->nsample + 1) * period, w;
            if (t > s->time + 1e-9 * h || imu->nsample >= imu->max_samples)
                break;
            w = (t - imu->prev_time) / h;
            if (w > 1.0)
                w = 1.0;
            for (i = 0; i < imu->cfg.nsite; i++) {
                double *o = tn_imu_at(imu, imu->nsample, i);
                for (c = 0; c < TN_IMU_CHANNELS; c++)
                    o[c] = imu->prev_read[i][c] + w * (now[i][c] - imu->prev_read[i][c]);
            }
            imu->nsample++;
        }
    }
    memcpy(imu->prev_read, now, sizeof now);
    memcpy(imu->prev_vel, vel, sizeof vel);
    imu->prev_time = s->time;
    imu->steps++;
}

void tn_imu_print_csv(const tn_imu *imu, FILE *f)
{
    static const char *const axis[] = {"ax", "ay", "az", "gx", "gy", "gz"};
    long k;
    int i, c;
    fprintf(f, "# tentou virtual IMU, %g Hz, point samples of the physics step's readings\n",
            imu->cfg.rate);
    fprintf(f, "# time: s from the start of the fall (the push begins at its start time)\n");
    fprintf(f, "# SITE_ax, SITE_ay, SITE_az: specific force (acceleration minus gravity) in the "
               "sensor's axes, m/s^2; +9.81 along the up axis at rest, 0 in free fall\n");
    fprintf(f, "# SITE_gx, SITE_gy, SITE_gz: angular velocity in the sensor's axes, rad/s\n");
    fprintf(f, "time");
    for (i = 0; i < imu->cfg.nsite; i++)
        for (c = 0; c < TN_IMU_CHANNELS; c++)
            fprintf(f, ",%s_%s", imu->cfg.site[i].name, axis[c]);
    fputc('\n', f);
    for (k = 0; k < imu->nsample; k++) { /* a line at a time, the samples as "%.6g" */
        char line[32 + TN_IMU_MAX_SITES * TN_IMU_CHANNELS * TNI_G6_MAX];
        int n = snprintf(line, 32, "%.6f", (double)(k + 1) / imu->cfg.rate);
        for (i = 0; i < imu->cfg.nsite; i++) {
            const double *o = tn_imu_at(imu, k, i);
            for (c = 0; c < TN_IMU_CHANNELS; c++) {
                line[n++] = ',';
                n += tni_format_g6(o[c], line + n);
            }
        }
        line[n++] = '\n';
        fwrite(line, 1, (size_t)n, f);
    }
}
