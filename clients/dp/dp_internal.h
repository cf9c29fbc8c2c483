/* dp_internal.h — helpers shared by the DP console's files (internal). */
#ifndef SHIPSIM_DP_INTERNAL_H
#define SHIPSIM_DP_INTERNAL_H

#include "shipsim/dp_console.h"

/* Raise and clear the alarms for the console's state after a step (dp_alarms.c). */
void shipsim__dp_alarms_update(shipsim_dp_console *c);

#endif
