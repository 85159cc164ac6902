/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_status.h - status codes of the ipe core and their names and messages.
 *
 * Every function of the core that can fail returns an int status: IPE_SUCCESS (0),
 * a positive value for information (the result is valid, something is worth a warning), or
 * a negative value for a failure (outputs are left as they were). Functions that validate
 * user input also write a message naming the offending parameter into a caller buffer.
 * The core never prints, exits or aborts.
 */
#ifndef IPE_STATUS_H
#define IPE_STATUS_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* X(name, value, message): the one list of codes. */
#define IPE_STATUS_LIST(X)                                                                         \
    X(IPE_SUCCESS, 0, "success")                                                                   \
    X(IPE_WPROTRUDES, 1, "the inclusion sphere pokes out of the ellipsoid surface")                \
    X(IPE_EINVAL, -1, "invalid argument")                                                          \
    X(IPE_EDOMAIN, -2, "argument outside the model's range of validity")                           \
    X(IPE_ENONFINITE, -3, "non-finite value (NaN or Inf) in the input or the result")              \
    X(IPE_ESTEP, -4, "step size underflow: the integrator cannot meet the tolerance")              \
    X(IPE_ENOCONV, -5, "iteration did not converge")                                               \
    X(IPE_EMODEL, -6, "the integrator cannot integrate this model")                                \
    X(IPE_EMAXSTEPS, -7, "the sub-step limit was reached before the end of the interval")

enum {
#define IPE_STATUS_ENUM(name, value, msg) name = value,
    IPE_STATUS_LIST(IPE_STATUS_ENUM)
#undef IPE_STATUS_ENUM
};

/* Length of the message buffers filled by validating functions (enough for any message). */
#define IPE_MSG_LEN 256

/* "IPE_EINVAL" for IPE_EINVAL; "IPE_UNKNOWN" for a value not in the list. */
const char *ipe_status_name(int status);

/* One-line description of a status code. */
const char *ipe_status_message(int status);

#ifdef __cplusplus
}
#endif

#endif /* IPE_STATUS_H */
