/* cornertrack: the whole public API. */
#ifndef CORNERTRACK_H
#define CORNERTRACK_H

#include "ct-box.h"
#include "ct-error.h"
#include "ct-image.h"
#include "ct-params.h"
#include "ct-rng.h"
#include "ct-tracker.h"
#include "ct-klt.h"
#include "ct-detect.h"

#endif
