// A Progress that draws one self-overwriting line on stderr when stderr is a terminal (and prints
// nothing otherwise, so logs and CI output stay clean). Throttled; safe to call from any thread.
#pragma once

#include "util/progress.h"

namespace pvtc::cli {

Progress terminal_progress();

}  // namespace pvtc::cli
