/* tentou: a virtual inertial measurement unit -- what a body-worn accelerometer and gyroscope
 * would read during a simulated fall.
 *
 * A site is a sensor fixed on a link: its origin at an offset in the link frame, its axes
 * rotated from the link's by a mounting rotation. At every physics step the unit computes, for
 * each site, the specific force (acceleration minus gravity, so that a sensor at rest reads
 * +|g| along its up axis and one in free fall reads 0) and the angular velocity, both in the
 * sensor's own axes. The acceleration is the change of the sensor point's world velocity over
 * the step divided by the step (exact for the step's mean), so no extra dynamics evaluation is
 * needed. The samples at the chosen rate are these per-step readings linearly interpolated to
 * the sample instants t = T, 2T, ... (T = 1 / rate): point samples, no anti-aliasing filter.
 * The readings are ideal; a noise and bias model is applied on top by the caller
 * (tn_study's sweep does it with a seeded stream). */
#ifndef TENTOU_IMU_H
#define TENTOU_IMU_H

#include <stdio.h>

#include "dynamics.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TN_IMU_MAX_SITES 8
#define TN_IMU_CHANNELS 6 /* per site: accelerometer x y z (m/s^2), gyroscope x y z (rad/s) */

typedef struct tn_imu_site {
    char name[TN_NAME_MAX]; /* column prefix in the CSV, e.g. "waist" */
    int link;               /* link the sensor is fixed on */
    double offset[3];       /* sensor origin in the link frame (m) */
    double rot[9];          /* sensor axes in the link frame (columns), row-major */
} tn_imu_site;

typedef struct tn_imu_config {
    int nsite;
    tn_imu_site site[TN_IMU_MAX_SITES];
    double rate; /* samples per second, at most one per physics step */
} tn_imu_config;

typedef struct tn_imu {
    tn_imu_config cfg;
    long nsample;      /* samples taken */
    long max_samples;  /* room in sample (from the duration given to tn_imu_init) */
    double *sample;    /* max_samples x nsite x TN_IMU_CHANNELS, owned */
    /* private: the last physics step's readings and the sensor points' velocities */
    double prev_time;
    double prev_read[TN_IMU_MAX_SITES][TN_IMU_CHANNELS];
    double prev_vel[TN_IMU_MAX_SITES][3];
    int steps;         /* physics states recorded */
} tn_imu;

/* Rotation matrix (row-major) of mounting angles roll, pitch, yaw (rad) about the link's x, y,
 * z: R = Rz(yaw) Ry(pitch) Rx(roll), the sensor axes as columns. */
TN_API void tn_imu_mounting(double roll, double pitch, double yaw, double rot[9]);

/* Allocates room for duration seconds of samples (the only allocation) and checks the sites
 * against m and the rate against the step. Free with tn_imu_free. */
TN_API tn_status tn_imu_init(tn_imu *imu, const tn_model *m, const tn_imu_config *cfg,
                             double duration, tn_error *err);
TN_API void tn_imu_free(tn_imu *imu);
/* Records the state s: call once for the start state and after every tn_step (it needs the
 * step's kinematics). Never allocates; samples past max_samples are dropped. */
TN_API void tn_imu_record(tn_imu *imu, const tn_model *m, const tn_state *s);
/* Sample k of site i: its TN_IMU_CHANNELS values. */
TN_API double *tn_imu_at(const tn_imu *imu, long k, int i);
/* Writes the samples as CSV: '#' comment lines with units, a header row, one row per sample
 * (time, then per site ax ay az gx gy gz). */
TN_API void tn_imu_print_csv(const tn_imu *imu, FILE *f);

#ifdef __cplusplus
}
#endif
#endif
