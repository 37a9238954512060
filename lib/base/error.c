/* Status names and the caller-owned error report. */
#include "tentou/base.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

const char *tn_status_string(tn_status code)
{
    switch (code) {
    case TN_OK: return "ok";
    case TN_ERR_ARG: return "invalid argument";
    case TN_ERR_IO: return "input/output error";
    case TN_ERR_PARSE: return "parse error";
    case TN_ERR_SCHEMA: return "schema error";
    case TN_ERR_MODEL: return "invalid model";
    case TN_ERR_NONFINITE: return "non-finite state";
    case TN_ERR_NOMEM: return "out of memory";
    }
    return "unknown status";
}

void tn_error_clear(tn_error *err)
{
    if (err)
        memset(err, 0, sizeof *err);
}

tn_status tn_error_set(tn_error *err, tn_status code, const char *file, int line, int column,
                       const char *fmt, ...)
{
    va_list ap;
    if (!err)
        return code;
    err->code = code;
    snprintf(err->file, sizeof err->file, "%s", file ? file : "");
    err->line = line;
    err->column = column;
    va_start(ap, fmt);
    vsnprintf(err->message, sizeof err->message, fmt, ap);
    va_end(ap);
    return code;
}

int tn_error_format(const tn_error *err, char *buf, size_t size)
{
    if (!err->file[0])
        return snprintf(buf, size, "error: %s", err->message);
    if (err->line <= 0)
        return snprintf(buf, size, "%s: error: %s", err->file, err->message);
    if (err->column <= 0)
        return snprintf(buf, size, "%s:%d: error: %s", err->file, err->line, err->message);
    return snprintf(buf, size, "%s:%d:%d: error: %s", err->file, err->line, err->column,
                    err->message);
}
