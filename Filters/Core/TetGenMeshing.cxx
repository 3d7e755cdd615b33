// SPDX-License-Identifier: AGPL-3.0-or-later
#include "TetGenMeshing.h"
