/* Internal: the study variables' table -- the one place that names each variable, its unit,
 * its meaning and its allowed range (the loader checks against it, the dataset writer and its
 * schema print from it). Not installed. */
#ifndef TENTOU_STUDY_VARS_H
#define TENTOU_STUDY_VARS_H

#include "tentou/study.h"

typedef struct tni_study_var_info {
    const char *section;  /* "" top level, else "body", "push" or "floor" in the study file */
    const char *key;      /* its key there */
    const char *column;   /* its column in the dataset */
    const char *unit;     /* "" when none */
    const char *meaning;  /* one phrase */
    int text;             /* 1: a text variable (its levels are strings) */
    double min, max;      /* numbers: the allowed closed range */
} tni_study_var_info;

extern const tni_study_var_info tni_study_vars[TN_VAR_COUNT];

#endif
