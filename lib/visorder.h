#pragma once
// visorder: exact visibility ordering of unstructured meshes. The umbrella header of the
// installed library; include the folder headers directly for faster builds.
#include "core/error.h"
#include "core/json.h"
#include "mesh/mesh.h"
#include "predicates/predicates.h"
#include "view/view.h"
