/* tentou (転倒, "a fall"): simulates how a human body falls.
 * The umbrella header: include this one. */
#ifndef TENTOU_H
#define TENTOU_H

#define TN_VERSION_MAJOR 0
#define TN_VERSION_MINOR 1
#define TN_VERSION_PATCH 0
#define TN_VERSION_STRING "0.1.0"

#include "tentou/base.h"
#include "tentou/model.h"
#include "tentou/loader.h"
#include "tentou/dynamics.h"
#include "tentou/damage.h"
#include "tentou/imu.h"
#include "tentou/labels.h"
#include "tentou/scenario.h"
#include "tentou/trajectory.h"
#include "tentou/urdf.h"
#include "tentou/mjcf.h"
#include "tentou/bvh.h"
#include "tentou/rng.h"
#include "tentou/ga.h"
#include "tentou/fitness.h"
#include "tentou/scene.h"
#include "tentou/study.h"

#endif
