/* SPDX-License-Identifier: GPL-3.0-or-later
 *
 * ipe_status.c - names and messages of status codes (the list lives in ipe_status.h).
 */
#include "ipe_status.h"

const char *ipe_status_name(int status)
{
    switch (status) {
#define IPE_STATUS_NAME(name, value, msg)                                                          \
    case value:                                                                                    \
        return #name;
        IPE_STATUS_LIST(IPE_STATUS_NAME)
#undef IPE_STATUS_NAME
        default:
            return "IPE_UNKNOWN";
    }
}

const char *ipe_status_message(int status)
{
    switch (status) {
#define IPE_STATUS_MSG(name, value, msg)                                                           \
    case value:                                                                                    \
        return msg;
        IPE_STATUS_LIST(IPE_STATUS_MSG)
#undef IPE_STATUS_MSG
        default:
            return "unknown status code";
    }
}
