#include "editor/document/disk_fingerprint.hpp"

#include <QCryptographicHash>
#include <QFile>
#include <QFileInfo>

namespace floorcue::editor {

namespace {

QString qpath(const std::filesystem::path& path) { return QString::fromStdString(path.string()); }

}  // namespace

DiskFingerprint fingerprint_file(const std::filesystem::path& path) {
  QFile file(qpath(path));
  if (!file.open(QIODevice::ReadOnly)) return {};
  DiskFingerprint fp;
  fp.exists = true;
  fp.modified = QFileInfo(file).lastModified();
  const QByteArray bytes = file.readAll();
  fp.size_bytes = bytes.size();
  fp.sha256 = QCryptographicHash::hash(bytes, QCryptographicHash::Sha256);
  return fp;
}

DiskFingerprint fingerprint_bytes(const std::filesystem::path& path, const std::string& bytes) {
  DiskFingerprint fp;
  fp.exists = true;
  fp.modified = QFileInfo(qpath(path)).lastModified();
  fp.size_bytes = static_cast<qint64>(bytes.size());
  fp.sha256 = QCryptographicHash::hash(QByteArrayView(bytes.data(), static_cast<qsizetype>(bytes.size())),
                                       QCryptographicHash::Sha256);
  return fp;
}

}  // namespace floorcue::editor
