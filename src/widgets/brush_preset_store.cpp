#include "widgets/brush_preset_store.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>
#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include "pipeline/edit/stroke_settings_json.h"
#include "pipeline/model/error.h"

namespace tvm {

using nlohmann::json;

namespace {

const std::string kFormat = "tvm-brush-presets";
const std::string kName = "name";

// The ranges the brush dock's controls show: a preset cannot set what the dock cannot.
SettingsReading presetReading(std::string path) {
  SettingsReading how;
  how.keysRequired = false;
  how.radius = {1e-9, 1e9};
  how.strength = {0, 1};
  how.carryNeighbors = {3, 256};
  how.halfWidth = {0, 1e5};
  how.surfaceNeighbors = {0, 64};  // 0: automatic
  how.path = std::move(path);
  return how;
}

// The keys a preset holds of the brush and the binding: the dock's. Others, such as a
// sequence's paint, are neither written nor read.
const std::vector<std::string> kBrushKeys = {"falloff", "strength", "affinityAware"};
const std::vector<std::string> kSurfaceKeys = {"weights", "neighbors"};

// The listed keys of an object (a value that is not an object is left to the reader to name).
json only(const json& object, const std::vector<std::string>& keys) {
  if (!object.is_object()) return object;
  json part = json::object();
  for (const std::string& key : keys)
    if (object.contains(key)) part[key] = object.at(key);
  return part;
}

QString qtext(const std::string& text) {
  return QString::fromStdString(text);
}

// Line and column (1-based) of a byte offset, for a parse error a person can find.
QString lineAndColumn(const QByteArray& data, int offset) {
  int line = 1, column = 1;
  for (int i = 0; i < std::min<int>(offset, static_cast<int>(data.size())); ++i) {
    if (data[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return QStringLiteral("line %1, column %2").arg(line).arg(column);
}

}  // namespace

json presetJson(const BrushSettings& s) {
  json preset = only(toJson(s.brush), kBrushKeys);
  preset["carry"] = toJson(s.carry);
  preset["surface"] = only(toJson(s.surface), kSurfaceKeys);
  return preset;
}

BrushSettings presetSettings(const json& preset, const BrushSettings& base) {
  if (!preset.is_object()) throw Error("expected an object, got " + preset.dump());
  BrushSettings s = base;
  s.brush = brushFromJson(only(preset, kBrushKeys), base.brush, presetReading(""));
  if (preset.contains("carry"))
    s.carry = carryFromJson(preset.at("carry"), base.carry, presetReading("carry"));
  if (preset.contains("surface"))
    s.surface = bindingFromJson(only(preset.at("surface"), kSurfaceKeys), base.surface,
                                presetReading("surface"));
  return s;
}

bool samePresetSettings(const BrushSettings& a, const BrushSettings& b) {
  return presetJson(a) == presetJson(b);
}

BrushPresetStore::BrushPresetStore(QString builtInFile, QString userFile)
    : builtInFile_(std::move(builtInFile)), userFile_(std::move(userFile)) {}

QString BrushPresetStore::builtInPath() {
  return QStringLiteral(":/tvm/brush_presets.json");
}

QString BrushPresetStore::defaultUserPath() {
  return QStandardPaths::writableLocation(QStandardPaths::AppConfigLocation) +
         QStringLiteral("/brush_presets.json");
}

void BrushPresetStore::load() {
  builtIn_.clear();
  user_.clear();
  unreadEntries_ = json::array();
  userFileUnparsable_ = false;
  problems_.clear();
  read(builtInFile_, true, builtIn_, nullptr);
  if (QFileInfo::exists(userFile_)) read(userFile_, false, user_, &unreadEntries_);
}

void BrushPresetStore::read(const QString& file, bool builtIn, std::vector<BrushPreset>& out,
                            json* kept) {
  const QString where = QDir::toNativeSeparators(file);
  QFile in(file);
  if (!in.open(QIODevice::ReadOnly)) {
    problems_ << QStringLiteral("%1: cannot read (%2)").arg(where, in.errorString());
    if (!builtIn) userFileUnparsable_ = true;
    return;
  }
  const QByteArray data = in.readAll();
  auto unusable = [&](const QString& why) {
    problems_ << QStringLiteral("%1: %2; its presets are not loaded%3")
                     .arg(where, why,
                          builtIn ? QString()
                                  : QStringLiteral(" (the file is kept as %1.unreadable when "
                                                   "a preset is next saved)")
                                        .arg(QFileInfo(file).fileName()));
    if (!builtIn) userFileUnparsable_ = true;
  };
  json root;
  try {
    root = json::parse(data.begin(), data.end());
  } catch (const json::parse_error& e) {
    // "[json.exception.parse_error.101] parse error at line 3, column 27: syntax error …"
    const std::string message = e.what();
    const size_t colon = message.find(": ");
    unusable(QStringLiteral("not valid JSON at %1: %2")
                 .arg(lineAndColumn(data, static_cast<int>(e.byte) - 1),
                      qtext(colon == std::string::npos ? message : message.substr(colon + 2))));
    return;
  }
  if (!root.is_object() || root.value("format", json()) != kFormat ||
      !root.value("presets", json()).is_array()) {
    unusable(QStringLiteral("expected an object with \"format\": \"%1\" and a \"presets\" array")
                 .arg(qtext(kFormat)));
    return;
  }
  const json& entries = root.at("presets");
  for (size_t i = 0; i < entries.size(); ++i) {
    const json& entry = entries[i];
    const json nameValue = entry.is_object() ? entry.value(kName, json()) : json();
    const QString name =
        nameValue.is_string() ? qtext(nameValue.get<std::string>()).trimmed() : QString();
    QString why;
    if (!entry.is_object() || name.isEmpty()) {
      why = QStringLiteral("expected an object with a non-empty \"name\"");
    } else if (find(name) != nullptr ||
               std::any_of(out.begin(), out.end(),
                           [&](const BrushPreset& p) { return p.name == name; })) {
      why = QStringLiteral("the name is already taken");
    } else {
      try {
        presetSettings(entry, BrushSettings{});  // validates every key
      } catch (const std::exception& error) {
        why = QString::fromUtf8(error.what());
      }
    }
    if (why.isEmpty()) {
      json keys = entry;
      keys.erase(kName);
      out.push_back({name, std::move(keys), builtIn});
    } else {
      problems_ << QStringLiteral("%1: preset %2%3: %4")
                       .arg(where)
                       .arg(i + 1)
                       .arg(name.isEmpty() ? QString() : QStringLiteral(" (\"%1\")").arg(name))
                       .arg(why);
      if (kept) kept->push_back(entry);
    }
  }
}

std::vector<BrushPreset> BrushPresetStore::presets() const {
  std::vector<BrushPreset> all = builtIn_;
  all.insert(all.end(), user_.begin(), user_.end());
  return all;
}

const BrushPreset* BrushPresetStore::find(const QString& name) const {
  for (const auto* list : {&builtIn_, &user_})
    for (const BrushPreset& preset : *list)
      if (preset.name == name) return &preset;
  return nullptr;
}

BrushSettings BrushPresetStore::apply(const BrushPreset& preset,
                                      const BrushSettings& settings) const {
  return presetSettings(preset.json, settings);  // validated when read
}

bool BrushPresetStore::checkName(const QString& name, const QString& except, QString* error) const {
  const BrushPreset* existing = find(name);
  if (name.trimmed().isEmpty()) {
    if (error) *error = QStringLiteral("A preset needs a name.");
    return false;
  }
  if (existing && existing->builtIn) {
    if (error)
      *error = QStringLiteral("\"%1\" is a built-in preset; choose another name.").arg(name);
    return false;
  }
  if (existing && name != except) {
    if (error) *error = QStringLiteral("A preset named \"%1\" exists already.").arg(name);
    return false;
  }
  return true;
}

bool BrushPresetStore::save(const QString& rawName, const BrushSettings& settings, QString* error) {
  const QString name = rawName.trimmed();
  if (!checkName(name, name, error)) return false;
  std::vector<BrushPreset> user = user_;
  const BrushPreset preset{name, presetJson(settings), false};
  auto same = std::find_if(user.begin(), user.end(), [&](const auto& p) { return p.name == name; });
  if (same != user.end()) {
    *same = preset;  // saving under an existing user name updates it
  } else {
    user.push_back(preset);
  }
  if (!write(user, error)) return false;
  user_ = std::move(user);
  return true;
}

bool BrushPresetStore::rename(const QString& from, const QString& rawTo, QString* error) {
  const QString to = rawTo.trimmed();
  const BrushPreset* existing = find(from);
  if (!existing || existing->builtIn) {
    if (error) *error = QStringLiteral("Only your own presets can be renamed.");
    return false;
  }
  if (!checkName(to, from, error)) return false;
  std::vector<BrushPreset> user = user_;
  for (BrushPreset& preset : user)
    if (preset.name == from) preset.name = to;
  if (!write(user, error)) return false;
  user_ = std::move(user);
  return true;
}

bool BrushPresetStore::remove(const QString& name, QString* error) {
  const BrushPreset* existing = find(name);
  if (!existing || existing->builtIn) {
    if (error) *error = QStringLiteral("Only your own presets can be deleted.");
    return false;
  }
  std::vector<BrushPreset> user = user_;
  std::erase_if(user, [&](const BrushPreset& p) { return p.name == name; });
  if (!write(user, error)) return false;
  user_ = std::move(user);
  return true;
}

bool BrushPresetStore::write(const std::vector<BrushPreset>& user, QString* error) {
  const QString where = QDir::toNativeSeparators(userFile_);
  auto failed = [&](const QString& why) {
    if (error) *error = QStringLiteral("%1: %2").arg(where, why);
    return false;
  };
  if (!QDir().mkpath(QFileInfo(userFile_).absolutePath()))
    return failed(QStringLiteral("cannot create its folder"));
  if (userFileUnparsable_ && QFileInfo::exists(userFile_)) {
    // Whatever is in it may be presets the user can still rescue by hand.
    const QString aside = userFile_ + QStringLiteral(".unreadable");
    QFile::remove(aside);
    if (!QFile::copy(userFile_, aside))
      return failed(QStringLiteral("cannot keep a copy of the unreadable file as %1")
                        .arg(QDir::toNativeSeparators(aside)));
  }
  json entries = json::array();
  for (const BrushPreset& preset : user) {
    json entry = preset.json;
    entry[kName] = preset.name.toStdString();
    entries.push_back(std::move(entry));
  }
  for (const json& unread : unreadEntries_)
    entries.push_back(unread);
  const json root = {{"format", kFormat}, {"version", 1}, {"presets", entries}};
  QSaveFile out(userFile_);
  if (!out.open(QIODevice::WriteOnly)) return failed(out.errorString());
  out.write(QByteArray::fromStdString(root.dump(2) + "\n"));
  if (!out.commit()) return failed(out.errorString());
  userFileUnparsable_ = false;
  return true;
}

}  // namespace tvm
