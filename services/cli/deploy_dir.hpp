#pragma once
// Where the shipped robots, motions and DDS profiles are: next to the installed binary
// (<prefix>/share/mato), else the source tree's deploy/ this binary was built from.
#include <string>

namespace mato::cli {

std::string default_deploy_dir();

}  // namespace mato::cli
