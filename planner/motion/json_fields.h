// Typed reads from a JSON document for the motion layer's input files (robot, environment geometry,
// plans). Every read names the file and the JSON path of the value it rejects: a missing field, a
// wrong type, a number that is not finite (NaN, inf), a vector of the wrong length.
#pragma once

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>

namespace foonkb::motion {

// A JSON value together with where it came from, so every error can say "file: /arms/0/base: ...".
struct JsonField {
  const nlohmann::json& value;
  std::string file;
  std::string path;  // JSON pointer of `value`

  JsonField at(const std::string& key) const;  // required member
  JsonField at(std::size_t index) const;       // required element
  bool has(const std::string& key) const;
  std::size_t size() const;  // elements of an array (throws if not an array)

  double number() const;  // finite
  double positive_number() const;
  std::string text() const;
  Eigen::Vector3d vector3() const;
  // {"position":[x,y,z], "rpy":[roll,pitch,yaw]} (rpy optional): Rz(yaw) Ry(pitch) Rx(roll).
  Eigen::Isometry3d pose() const;

  [[noreturn]] void fail(const std::string& message) const;  // BadInput at this field
};


}  // namespace foonkb::motion
