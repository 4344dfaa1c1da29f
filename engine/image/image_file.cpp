#include "engine/image/image_file.hpp"

#include <algorithm>

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include "engine/core/file.hpp"

namespace fovea::image {
namespace {

// OpenImageIO picks the format from the extension, so the temporary name
// keeps it: "shot.png" is written as "shot.tmp-PID.png" first.
std::filesystem::path temporaryFor(const std::filesystem::path& path) {
  auto temporary = path;
  temporary.replace_filename(
      core::concat(path.stem().string(), ".tmp-", ::getpid(), path.extension().string()));
  return temporary;
}

core::Result<void> checkShape(const std::filesystem::path& path, int width, int height,
                              int channels, size_t values) {
  if (width <= 0 || height <= 0 || channels <= 0 || channels > 4)
    return core::fail(path.string(), ": cannot write a ", width, "x", height, "x", channels,
                      " image; expected a positive size and 1 to 4 channels");
  if (values !=
      static_cast<size_t>(width) * static_cast<size_t>(height) * static_cast<size_t>(channels))
    return core::fail(path.string(), ": ", values, " values given for a ", width, "x", height, "x",
                      channels, " image");
  return {};
}

core::Result<void> write(const std::filesystem::path& path, int width, int height, int channels,
                         OIIO::TypeDesc type, const void* pixels) {
  const auto temporary = temporaryFor(path);
  auto output = OIIO::ImageOutput::create(temporary.string());
  if (!output)
    return core::fail(path.string(), ": no image writer for the extension '",
                      path.extension().string(), "' (", OIIO::geterror(), ")");
  OIIO::ImageSpec spec(width, height, channels, type);
  // Our pixels are straight (unassociated) alpha; without this OIIO would
  // treat them as premultiplied and PNG would store altered colours.
  spec.attribute("oiio:UnassociatedAlpha", 1);
  if (!output->open(temporary.string(), spec) || !output->write_image(type, pixels) ||
      !output->close()) {
    std::error_code ec;
    std::filesystem::remove(temporary, ec);
    return core::fail(path.string(), ": writing failed: ", output->geterror());
  }
  return core::commitAtomicFile(temporary, path);
}

template <class ImageT>
core::Result<ImageT> read(const std::filesystem::path& path, OIIO::TypeDesc type) {
  // Keep stored values as they are (no premultiplication on read).
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input) return core::fail(path.string(), ": cannot read the image: ", OIIO::geterror());
  const OIIO::ImageSpec& spec = input->spec();
  ImageT image;
  image.width = spec.width;
  image.height = spec.height;
  image.channels = spec.nchannels;
  image.pixels.resize(static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) *
                      static_cast<size_t>(spec.nchannels));
  if (!input->read_image(0, 0, 0, spec.nchannels, type, image.pixels.data()))
    return core::fail(path.string(), ": decoding failed: ", input->geterror());
  return image;
}

}  // namespace

core::Result<void> writeImage(const std::filesystem::path& path, const Image8& image) {
  if (auto ok = checkShape(path, image.width, image.height, image.channels, image.pixels.size());
      !ok)
    return ok;
  return write(path, image.width, image.height, image.channels, OIIO::TypeDesc::UINT8,
               image.pixels.data());
}

core::Result<void> writeImage(const std::filesystem::path& path, const ImageFloat& image) {
  if (auto ok = checkShape(path, image.width, image.height, image.channels, image.pixels.size());
      !ok)
    return ok;
  return write(path, image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT,
               image.pixels.data());
}

core::Result<Image8> readImage8(const std::filesystem::path& path) {
  return read<Image8>(path, OIIO::TypeDesc::UINT8);
}

core::Result<ImageFloat> readImageFloat(const std::filesystem::path& path) {
  return read<ImageFloat>(path, OIIO::TypeDesc::FLOAT);
}

}  // namespace fovea::image
