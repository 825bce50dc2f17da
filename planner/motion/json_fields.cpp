#include "planner/motion/json_fields.h"

#include <algorithm>
#include <cmath>

#include "src/model/error.h"

namespace foonkb::motion {

void JsonField::fail(const std::string& message) const {
  throw Error(ErrorKind::BadInput, message, Location{file, 0, path.empty() ? "/" : path});
}

JsonField JsonField::at(const std::string& key) const {
  if (!value.is_object()) fail("expected an object");
  auto found = value.find(key);
  if (found == value.end()) fail("missing field \"" + key + "\"");
  return {*found, file, path + "/" + key};
}

JsonField JsonField::at(std::size_t index) const {
  if (!value.is_array()) fail("expected an array");
  if (index >= value.size()) fail("missing element " + std::to_string(index));
  return {value[index], file, path + "/" + std::to_string(index)};
}

bool JsonField::has(const std::string& key) const { return value.is_object() && value.contains(key); }

std::size_t JsonField::size() const {
  if (!value.is_array()) fail("expected an array");
  return value.size();
}

double JsonField::number() const {
  if (!value.is_number()) fail(std::string("expected a number, got ") + value.type_name());
  double result = value.get<double>();
  if (!std::isfinite(result)) fail("expected a finite number");
  return result;
}

double JsonField::positive_number() const {
  double result = number();
  if (result <= 0) fail("expected a positive number, got " + std::to_string(result));
  return result;
}

std::string JsonField::text() const {
  if (!value.is_string()) fail(std::string("expected a string, got ") + value.type_name());
  return value.get<std::string>();
}

Eigen::Vector3d JsonField::vector3() const {
  if (!value.is_array() || value.size() != 3) fail("expected an array of 3 numbers");
  return {at(std::size_t{0}).number(), at(1).number(), at(2).number()};
}

Eigen::Isometry3d JsonField::pose() const {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  result.translation() = at("position").vector3();
  if (has("rpy")) {
    Eigen::Vector3d rpy = at("rpy").vector3();
    result.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  }
  return result;
}

}  // namespace foonkb::motion
