#pragma once
// Everything a knotspan user touches, in one include (each part also stands alone).
#include "knotspan/errors.hpp"
#include "knotspan/plan.hpp"
#include "knotspan/render.hpp"
#include "knotspan/robot.hpp"
#include "knotspan/scene.hpp"
#include "knotspan/verify.hpp"
#include "knotspan/version.hpp"
#include "knotspan/world.hpp"
