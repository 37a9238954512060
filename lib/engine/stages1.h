/* The stages (stage_*.h) for one state at a time: the one-by-one path, on tn_state. */
#ifndef TENTOU_STAGES1_H
#define TENTOU_STAGES1_H

#include "tentou/dynamics.h"

#define TNI_W 1
#define TW_STATE tn_state
#include "stage_step.h"

#endif
