#include "widgets/brush_preset_store.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QSaveFile>
#include <QStandardPaths>
#include <algorithm>
#include <exception>

#include "widgets/brush_settings_json.h"

namespace tvm {

namespace {

const QString kFormat = QStringLiteral("tvm-brush-presets");
const QString kName = QStringLiteral("name");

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
  unreadEntries_ = {};
  userFileUnparsable_ = false;
  problems_.clear();
  read(builtInFile_, true, builtIn_, nullptr);
  if (QFileInfo::exists(userFile_)) read(userFile_, false, user_, &unreadEntries_);
}

void BrushPresetStore::read(const QString& file, bool builtIn, std::vector<BrushPreset>& out,
                            QJsonArray* kept) {
  const QString where = QDir::toNativeSeparators(file);
  QFile in(file);
  if (!in.open(QIODevice::ReadOnly)) {
    problems_ << QStringLiteral("%1: cannot read (%2)").arg(where, in.errorString());
    if (!builtIn) userFileUnparsable_ = true;
    return;
  }
  const QByteArray data = in.readAll();
  QJsonParseError parse;
  const QJsonDocument document = QJsonDocument::fromJson(data, &parse);
  auto unusable = [&](const QString& why) {
    problems_ << QStringLiteral("%1: %2; its presets are not loaded%3")
                     .arg(where, why,
                          builtIn ? QString()
                                  : QStringLiteral(" (the file is kept as %1.unreadable when "
                                                   "a preset is next saved)")
                                        .arg(QFileInfo(file).fileName()));
    if (!builtIn) userFileUnparsable_ = true;
  };
  if (parse.error != QJsonParseError::NoError) {
    unusable(QStringLiteral("not valid JSON at %1: %2")
                 .arg(lineAndColumn(data, parse.offset), parse.errorString()));
    return;
  }
  const QJsonObject root = document.object();
  if (!document.isObject() || root.value(QStringLiteral("format")).toString() != kFormat ||
      !root.value(QStringLiteral("presets")).isArray()) {
    unusable(QStringLiteral("expected an object with \"format\": \"%1\" and a \"presets\" array")
                 .arg(kFormat));
    return;
  }
  const QJsonArray entries = root.value(QStringLiteral("presets")).toArray();
  for (qsizetype i = 0; i < entries.size(); ++i) {
    const QJsonValue entry = entries[i];
    const QString name = entry.toObject().value(kName).toString().trimmed();
    QString why;
    if (!entry.isObject() || name.isEmpty()) {
      why = QStringLiteral("expected an object with a non-empty \"name\"");
    } else if (find(name) != nullptr ||
               std::any_of(out.begin(), out.end(),
                           [&](const BrushPreset& p) { return p.name == name; })) {
      why = QStringLiteral("the name is already taken");
    } else {
      try {
        brushSettingsFromJson(entry.toObject(), BrushSettings{});  // validates every key
      } catch (const std::exception& error) {
        why = QString::fromUtf8(error.what());
      }
    }
    if (why.isEmpty()) {
      QJsonObject json = entry.toObject();
      json.remove(kName);
      out.push_back({name, json, builtIn});
    } else {
      problems_ << QStringLiteral("%1: preset %2%3: %4")
                       .arg(where)
                       .arg(i + 1)
                       .arg(name.isEmpty() ? QString() : QStringLiteral(" (\"%1\")").arg(name))
                       .arg(why);
      if (kept) kept->append(entry);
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
  return brushSettingsFromJson(preset.json, settings);  // validated when read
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
  const BrushPreset preset{name, brushSettingsToJson(settings), false};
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
  QJsonArray entries;
  for (const BrushPreset& preset : user) {
    QJsonObject json = preset.json;
    json.insert(kName, preset.name);
    entries.append(json);
  }
  for (const QJsonValue& unread : unreadEntries_)
    entries.append(unread);
  const QJsonObject root{{QStringLiteral("format"), kFormat},
                         {QStringLiteral("version"), 1},
                         {QStringLiteral("presets"), entries}};
  QSaveFile out(userFile_);
  if (!out.open(QIODevice::WriteOnly)) return failed(out.errorString());
  out.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
  if (!out.commit()) return failed(out.errorString());
  userFileUnparsable_ = false;
  return true;
}

}  // namespace tvm
