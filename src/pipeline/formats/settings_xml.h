#pragma once
// `<seq>/settings.xml`, where the published editor keeps the playback frame rate. Reading
// never fails: a missing or unusable file gives the default rate and a warning to show.
#include <filesystem>
#include <string>

namespace tvm {

constexpr double kDefaultFps = 30.0;

struct SequenceSettings {
  double fps = kDefaultFps;
  std::string warning;  // empty when the file was present and gave a frame rate
};

// The frame rate is the first element named fps, FPS, framerate or frameRate anywhere under
// the root, from its text or its `value` attribute; it must be a positive finite number.
SequenceSettings readSettingsXml(const std::filesystem::path& file);

// Writes `<settings><fps>…</fps></settings>`; throws Error naming the file on failure.
void writeSettingsXml(const std::filesystem::path& file, double fps);

}  // namespace tvm
