// Everything brink offers, in one include.
#pragma once

#include "brink/curve.hpp"
#include "brink/detect.hpp"
#include "brink/error.hpp"
#include "brink/exact.hpp"
#include "brink/features.hpp"
#include "brink/io.hpp"
#include "brink/mesh_io.hpp"
#include "brink/method.hpp"
#include "brink/methods.hpp"
#include "brink/metrics.hpp"
#include "brink/normals.hpp"
#include "brink/options.hpp"
#include "brink/result.hpp"
#include "brink/sampling.hpp"
#include "brink/share.hpp"
#include "brink/surface.hpp"
