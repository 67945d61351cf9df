// The test plugins' precompiled header (cmake/TestPch.cmake): what register.hpp and the opspace
// headers they include pull in, but nothing of opspace (the test plugins redefine its macros).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/dll/alias.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
