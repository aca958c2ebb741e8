/* cornertrack: status codes and the error report every fallible call fills. */
#ifndef CT_ERROR_H
#define CT_ERROR_H

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
  CT_OK = 0,
  CT_ERR_INVALID = -1,   /* an argument or parameter is out of its range */
  CT_ERR_NOMEM = -2,     /* an allocation failed */
  CT_ERR_INTERNAL = -3,  /* OpenCV or another layer failed; see the message */
  CT_ERR_NOT_FOUND = -4, /* no such target id */
  CT_ERR_FULL = -5       /* the tracker already holds max_targets targets */
} ct_status;

/* Filled by any call that takes one; the caller owns it and may pass NULL.
 * There is no global error state: each call reports through its own ct_error. */
typedef struct {
  ct_status code;
  char message[200];
} ct_error;

/* A static string naming the code, e.g. "invalid argument". */
const char *ct_status_name (ct_status code);

#ifdef __cplusplus
}
#endif
#endif
