#pragma once
// urdfdom's parser, safe to call from any thread (internal to RobotModel's loader).
//
// urdfdom reports problems only through console_bridge, whose output handler is one global
// pointer. A parse therefore runs under a process-wide mutex with an output handler that
// lives for the whole process installed; that handler hands each error to the parsing thread's
// own buffer (warnings, and messages logged meanwhile by other threads, go on to the handler
// that was installed before), and the previous handler is put back when the parse ends.

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace pedi::rbd::detail {

struct UrdfdomParse {
  urdf::ModelInterfaceSharedPtr model;  ///< null when urdfdom refused the document
  std::string errors;                   ///< urdfdom's error messages, "; "-separated
};

UrdfdomParse parseWithUrdfdom(const std::string& xml);

}  // namespace pedi::rbd::detail
