// Container input: every group read (checksum verified by the container) and decoded with the ideal
// profile; padding steps of the last group are dropped.
#include <string>

#include "codec/group_codec.h"
#include "container/container.h"
#include "container/decode.h"
#include "io/readers.h"
#include "util/error.h"

namespace pvtc::io {

Animation read_container(const std::filesystem::path& path, const Progress& progress) {
  const ContainerReader reader = ContainerReader::open(path);
  DecodeOptions ideal;  // the ideal profile: a container as input stands for the data it was made from
  ideal.ccc = reader.header().encoding.ccc;
  return decode_container(reader, ideal, progress);
}

}  // namespace pvtc::io
