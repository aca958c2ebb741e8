/* Status names and the one way the core fills a ct_error. */
#include "ct-error-private.h"

#include <stdarg.h>
#include <stdio.h>

const char *
ct_status_name (ct_status code)
{
  switch (code) {
    case CT_OK: return "ok";
    case CT_ERR_INVALID: return "invalid argument";
    case CT_ERR_NOMEM: return "out of memory";
    case CT_ERR_INTERNAL: return "internal error";
    case CT_ERR_NOT_FOUND: return "not found";
    case CT_ERR_FULL: return "tracker full";
  }
  return "unknown error";
}

ct_status
ct_error_set (ct_error *err, ct_status code, const char *fmt, ...)
{
  if (err != NULL) {
    va_list ap;
    err->code = code;
    va_start (ap, fmt);
    vsnprintf (err->message, sizeof err->message, fmt, ap);
    va_end (ap);
  }
  return code;
}
