/* Internal helper shared by the C core and the C++ shim. */
#ifndef CT_ERROR_PRIVATE_H
#define CT_ERROR_PRIVATE_H

#include "ct-error.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Writes code and a printf-style message into err (when err is not NULL) and
 * returns code, so that callers can write `return ct_error_set (err, ...)`. */
ct_status ct_error_set (ct_error *err, ct_status code, const char *fmt, ...)
    __attribute__ ((format (printf, 3, 4)));

#ifdef __cplusplus
}
#endif
#endif
