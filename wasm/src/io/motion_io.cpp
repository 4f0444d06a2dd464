// Choosing a loader and reading files.
#include <sys/stat.h>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

#include "io/text_scan.h"
#include "motionseg/error.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/motion_io.h"

namespace motionseg {

namespace {

bool isSeparator(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

// First whitespace-separated token, ignoring a UTF-8 byte order mark and '#' comment lines.
std::string_view firstToken(std::string_view text) {
  text = detail::withoutByteOrderMark(text);
  std::size_t i = 0;
  for (;;) {
    while (i < text.size() && isSeparator(text[i])) ++i;
    if (i >= text.size() || text[i] != '#') break;
    while (i < text.size() && text[i] != '\n' && text[i] != '\r') ++i;
  }
  std::size_t end = i;
  while (end < text.size() && !isSeparator(text[end])) ++end;
  return text.substr(i, end - i);
}

bool looksLikeAsf(std::string_view text) {
  const std::string_view head = text.substr(0, 4096);
  return head.find(":bonedata") != std::string_view::npos || head.find(":root") != std::string_view::npos ||
         head.find(":hierarchy") != std::string_view::npos;
}

}  // namespace

std::vector<std::pair<FileKind, std::vector<std::string>>> fileKindExtensions() {
  return {{FileKind::Bvh, {"bvh"}},
          {FileKind::Asf, {"asf"}},
          {FileKind::Amc, {"amc"}},
          {FileKind::Labels, {"csv", "json", "txt"}}};
}

FileKind fileKindByName(std::string_view fileName) {
  const std::size_t dot = fileName.rfind('.');
  if (dot == std::string_view::npos) return FileKind::Unknown;
  const std::string_view extension = fileName.substr(dot + 1);
  for (const auto& [kind, extensions] : fileKindExtensions())
    for (const std::string& e : extensions)
      if (detail::equalsIgnoreCase(extension, e)) return kind;
  return FileKind::Unknown;
}

FileKind fileKindOf(std::string_view fileName, std::string_view text) {
  const FileKind byName = fileKindByName(fileName);
  if (byName != FileKind::Unknown) return byName;
  if (detail::equalsIgnoreCase(firstToken(text), "HIERARCHY")) return FileKind::Bvh;
  return looksLikeAsf(text) ? FileKind::Asf : FileKind::Unknown;
}

const char* fileKindName(FileKind kind) {
  switch (kind) {
    case FileKind::Bvh:
      return "bvh";
    case FileKind::Asf:
      return "asf";
    case FileKind::Amc:
      return "amc";
    case FileKind::Labels:
      return "labels";
    case FileKind::Unknown:
      break;
  }
  return "unknown";
}

Motion loadMotion(std::string_view text, const std::string& fileName, std::string_view asfText,
                  const std::string& asfName) {
  const std::string_view first = firstToken(text);
  const FileKind kind = fileKindByName(fileName);
  if (detail::equalsIgnoreCase(first, "HIERARCHY") || kind == FileKind::Bvh) return parseBvh(text, fileName);
  const bool haveAsf = !asfName.empty() || !asfText.empty();
  if (!haveAsf) {
    if (looksLikeAsf(text) || kind == FileKind::Asf)
      throw InputError(fileName, 0, "this is an ASF skeleton: give the AMC motion as MOTION and this file with --asf");
    if (kind == FileKind::Amc || (!first.empty() && first[0] == ':'))
      throw InputError(fileName, 0, "an AMC motion needs its ASF skeleton (--asf FILE.asf)");
    throw InputError(fileName, 0,
                     "not a motion file: expected a BVH file (starting with HIERARCHY) or an AMC "
                     "file with its ASF skeleton (--asf)");
  }
  const AsfHandle asf = parseAsf(asfText, asfName.empty() ? std::string("skeleton.asf") : asfName);
  return parseAmc(asf, text, fileName);
}

// Plain stdio rather than <filesystem>: the same object file goes into the WebAssembly build,
// whose prebuilt libc++ has no filesystem library.
std::string readFile(const std::string& path) {
  const bool standardInput = path == "-";
  // Known before a byte is read: a folder, a device (/dev/zero would be read to the limit) or a
  // file over the limit (a sparse one costs nothing to make). Pipes and sockets have no size and
  // are bounded while reading; they are never seeked (Node's file system cannot seek them).
  struct stat info;
  bool regular = false;
  if (!standardInput && ::stat(path.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode)) throw InputError(path, 0, "is a directory, expected a file");
    if (S_ISCHR(info.st_mode) || S_ISBLK(info.st_mode))
      throw InputError(path, 0, "is a device, expected a file or a pipe");
    regular = S_ISREG(info.st_mode);
    if (regular && std::uintmax_t(info.st_size) > kMaxFileBytes)
      throw InputError(path, 0, "file is larger than the 1 GiB limit");
  }
  std::FILE* file = standardInput ? stdin : std::fopen(path.c_str(), "rb");
  if (!file) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  if (regular) text.reserve(std::size_t(info.st_size));  // the limit still holds if it grows meanwhile
  char buffer[1 << 16];
  int error = 0;
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, file);
    if (n == 0) {
      error = std::ferror(file) ? errno : 0;
      break;
    }
    if (text.size() + n > kMaxFileBytes) {
      if (!standardInput) std::fclose(file);
      throw InputError(path, 0, "file is larger than the 1 GiB limit");
    }
    text.append(buffer, n);
  }
  if (!standardInput) std::fclose(file);
  if (error) throw InputError(path, 0, std::string("read error: ") + std::strerror(error));
  return text;
}

Motion loadMotionFiles(const std::string& motionPath, const std::string& asfPath) {
  const std::string motionText = readFile(motionPath);
  if (asfPath.empty()) return loadMotion(motionText, motionPath);
  const std::string asfText = readFile(asfPath);
  return loadMotion(motionText, motionPath, asfText, asfPath);
}

}  // namespace motionseg
