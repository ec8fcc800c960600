// Reading OctoMap files without trusting them. OctoMap's readers recurse on whatever child
// bits the stream holds, with no depth limit and no end-of-file check, so a truncated or
// random-byte file can recurse forever or read uninitialised bytes. We therefore walk the
// node structure ourselves first (bounded by the tree depth and the bytes present) and hand
// OctoMap only a stream that we know is well formed, behind a canonical header.
#include <octomap/OcTree.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "core/hash64.h"
#include "core/scene.h"

namespace morphplan {
namespace {

constexpr int kTreeDepth = 16;  // OctoMap's fixed depth for OcTree
const char* kBinaryHeader = "# Octomap OcTree binary file";
const char* kFullHeader = "# Octomap OcTree file";

struct Header {
  std::string id;
  unsigned long long size = 0;
  double res = 0.0;
  std::size_t dataOffset = 0;
};

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// Parses the text header the way OctoMap does (keyword lines until "data"), strictly.
Header parseHeader(const std::string& bytes, const std::string& firstLine, const std::string& path) {
  std::size_t pos = bytes.find('\n');
  if (pos == std::string::npos || bytes.compare(0, std::strlen(firstLine.c_str()), firstLine) != 0)
    throw InputError(path, "not an OctoMap file (first line must start with '" + firstLine + "')");
  ++pos;
  Header h;
  bool haveId = false, haveSize = false, haveRes = false;
  // A header is short; refuse to scan megabytes of garbage for a "data" line.
  for (int lineNo = 0; lineNo < 64; ++lineNo) {
    if (pos >= bytes.size()) break;
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) break;
    const std::string line = trim(bytes.substr(pos, end - pos));
    pos = end + 1;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "data") {
      if (!haveId) h.id = "OcTree";  // OctoMap assumes an OcTree when the id is missing
      if (!haveSize || !haveRes) throw InputError(path, "corrupt OctoMap header (missing size or res)");
      h.dataOffset = pos;
      return h;
    }
    if (key == "id") {
      if (!(ls >> h.id)) throw InputError(path, "corrupt OctoMap header (bad id)");
      haveId = true;
    } else if (key == "size") {
      long long v = -1;
      if (!(ls >> v) || v < 0 || v > 0xffffffffLL)
        throw InputError(path, "corrupt OctoMap header (bad size)");
      h.size = static_cast<unsigned long long>(v);
      haveSize = true;
    } else if (key == "res") {
      if (!(ls >> h.res) || !std::isfinite(h.res) || h.res <= 0.0 || h.res > 100.0)
        throw InputError(path, "corrupt OctoMap header (bad resolution)");
      haveRes = true;
    } else {
      throw InputError(path, "corrupt OctoMap header (unknown keyword '" + key + "')");
    }
  }
  throw InputError(path, "corrupt OctoMap header (no 'data' line)");
}

// Walks the binary (.bt) node encoding: per inner node two bytes, 2 bits per child
// (01 occupied leaf, 10 free leaf, 11 inner node, 00 none); inner children follow depth-first.
class BinaryValidator {
 public:
  BinaryValidator(const std::string& bytes, std::size_t offset, const std::string& path)
      : bytes_(bytes), pos_(offset), path_(path) {}
  unsigned long long run() {
    node(0);
    return nodes_ + 1;  // + root
  }
  std::size_t end() const { return pos_; }

 private:
  void node(int depth) {
    if (pos_ + 2 > bytes_.size()) throw InputError(path_, "corrupt OctoMap file (truncated data)");
    const unsigned char a = static_cast<unsigned char>(bytes_[pos_]);
    const unsigned char b = static_cast<unsigned char>(bytes_[pos_ + 1]);
    pos_ += 2;
    int n = 0;
    for (int i = 0; i < 8; ++i) {
      const unsigned char byte = i < 4 ? a : b;
      const int k = i % 4;
      const int code = ((byte >> (2 * k)) & 1) | (((byte >> (2 * k + 1)) & 1) << 1);
      if (code != 0) ++nodes_;
      if (code == 3) ++n;
    }
    if (n > 0 && depth + 1 >= kTreeDepth)
      throw InputError(path_, "corrupt OctoMap file (nodes deeper than the tree depth)");
    for (int i = 0; i < n; ++i) node(depth + 1);
  }
  const std::string& bytes_;
  std::size_t pos_;
  const std::string& path_;
  unsigned long long nodes_ = 0;
};

// Walks the full (.ot) encoding of an OcTree: per node a float log-odds and one byte of child bits.
class FullValidator {
 public:
  FullValidator(const std::string& bytes, std::size_t offset, const std::string& path)
      : bytes_(bytes), pos_(offset), path_(path) {}
  unsigned long long run() {
    node(0);
    return nodes_;
  }
  std::size_t end() const { return pos_; }

 private:
  void node(int depth) {
    if (pos_ + sizeof(float) + 1 > bytes_.size())
      throw InputError(path_, "corrupt OctoMap file (truncated data)");
    float value = 0.0f;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(float));
    if (!std::isfinite(value)) throw InputError(path_, "corrupt OctoMap file (non-finite occupancy)");
    pos_ += sizeof(float);
    const unsigned char children = static_cast<unsigned char>(bytes_[pos_]);
    ++pos_;
    ++nodes_;
    if (children != 0 && depth >= kTreeDepth)
      throw InputError(path_, "corrupt OctoMap file (nodes deeper than the tree depth)");
    for (int i = 0; i < 8; ++i)
      if (children & (1u << i)) node(depth + 1);
  }
  const std::string& bytes_;
  std::size_t pos_;
  const std::string& path_;
  unsigned long long nodes_ = 0;
};

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path, "cannot read file");
  return buffer.str();
}

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  return true;
}

}  // namespace

std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string& path) {
  SceneLoadTimes ignored;
  return readOctreeFile(path, ignored);
}

std::shared_ptr<octomap::OcTree> readOctreeFile(const std::string& path, SceneLoadTimes& times,
                                                std::uint64_t* bytesDigest) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::string bytes = readAll(path);
  if (bytes.empty()) throw InputError(path, "file is empty");
  const bool full = endsWith(path, ".ot");
  const char* first = full ? kFullHeader : kBinaryHeader;
  const Header h = parseHeader(bytes, first, path);
  if (h.id != "OcTree") throw InputError(path, "unsupported octree type '" + h.id + "' (expected OcTree)");
  std::size_t end = h.dataOffset;
  unsigned long long nodes = 0;
  if (h.size > 0) {
    if (full) {
      FullValidator v(bytes, h.dataOffset, path);
      nodes = v.run();
      end = v.end();
    } else {
      BinaryValidator v(bytes, h.dataOffset, path);
      nodes = v.run();
      end = v.end();
    }
  }
  if (nodes != h.size) {
    std::ostringstream os;
    os << "corrupt OctoMap file (header says " << h.size << " nodes, data holds " << nodes << ")";
    throw InputError(path, os.str());
  }
  // The data is read by the header-only template code (no OctoMap header parsing, and none
  // of the library's debug chatter on stderr), into a tree made at the file's resolution.
  const auto t1 = Clock::now();
  std::istringstream stream(bytes.substr(h.dataOffset, end - h.dataOffset));
  auto tree = std::make_shared<octomap::OcTree>(h.res);
  if (h.size > 0) {
    if (full)
      tree->readData(stream);
    else
      tree->readBinaryData(stream);
  }
  if (tree->size() != h.size) throw InputError(path, "corrupt OctoMap file (node count mismatch)");
  if (bytesDigest) *bytesDigest = hash64(bytes.data(), bytes.size());
  times.readS += std::chrono::duration<double>(t1 - t0).count();
  times.octreeS += std::chrono::duration<double>(Clock::now() - t1).count();
  return tree;
}

}  // namespace morphplan
