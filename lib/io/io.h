/* Internal declarations shared by the file-format layer's files (lib/io). */
#ifndef TENTOU_IO_H
#define TENTOU_IO_H

#include "tentou/model.h"

/* Reads the body file and applies the range table (NULL: none) into m, without finishing it,
 * so that a scenario can set its options and damage weights first; on failure m is empty. */
tn_status tni_model_read(tn_model *m, const char *body_path, const char *ranges_path,
                         tn_error *err);
/* tn_model_finish, its errors naming the body file; on failure m is empty. */
tn_status tni_model_finish(tn_model *m, const char *body_path, tn_error *err);

#endif
