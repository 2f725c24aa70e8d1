// Previews of a rendered sequence made from its EXR files: what `render` writes after a whole
// sequence and `preview` writes for a farm's sequence once every chunk is done.
#pragma once

#include <functional>

#include "noisefarm/job.h"

namespace noisefarm::cli {

// Writes the job's MP4 and GIF previews (those it asks for, of 2 frames or more) from its EXR
// files in frame order, saying where on stdout unless `quiet`. Without ffmpeg, says so on
// stderr and writes none. Stops, leaving no file, when `stopped` turns true.
void writeVideos(const Job& job, bool quiet, const std::function<bool()>& stopped);

}  // namespace noisefarm::cli
