// .keys files in the format registry: an Asset with one clip and no character, read for
// AssetSpec::clipsFor's skeleton when the caller names one (keys_file.hpp says why it
// matters); and a writer of an asset's first clip for its character.
#pragma once

#include "core/io/format_registry.hpp"

namespace marionette {

AssetFormat keysFormat();
AssetWriter keysWriter();

}  // namespace marionette
