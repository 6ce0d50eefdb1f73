#pragma once
// A checkpoint on disk: one HDF5 file of named datasets of doubles and named text attributes,
// with a format version. Written by rank 0 to a temporary and renamed over the old one (a
// killed run leaves the previous checkpoint or the new one, never a partial file); read by
// every rank.
//
//   /format            attribute, "grip checkpoint <version>"
//   /<text name>       attributes (the scene's fingerprint: what a restart must match)
//   /<dataset name>    1-D double datasets (names like "nodal.u", "contact.road")
#include <map>
#include <string>
#include <vector>

namespace grip {

class CheckpointFile {
 public:
  static constexpr int kFormat = 6;

  void put(const std::string& name, std::vector<double> values) { data_[name] = std::move(values); }
  void put_text(const std::string& name, const std::string& value) { text_[name] = value; }
  bool has(const std::string& name) const { return data_.count(name) > 0; }
  /// Throws std::runtime_error naming the dataset if it is missing.
  const std::vector<double>& get(const std::string& name) const;
  /// "" if absent
  std::string text(const std::string& name) const;
  const std::map<std::string, std::string>& texts() const { return text_; }
  int format() const { return format_; }

  /// Writes path (via path.tmp and a rename). Throws std::runtime_error on an HDF5 failure.
  void write(const std::string& path) const;
  /// Reads path; throws std::runtime_error naming the file if it is not a readable checkpoint.
  static CheckpointFile read(const std::string& path);

 private:
  std::map<std::string, std::vector<double>> data_;
  std::map<std::string, std::string> text_;
  int format_ = kFormat;
};

}  // namespace grip
