// common/team/core in one include: formation, costs, roles and the two assignment methods (no DDS).
#pragma once

#include "team/core/assignment.h"
#include "team/core/auction.h"
#include "team/core/field_geometry.h"
#include "team/core/formation.h"
#include "team/core/min_max_assignment.h"
#include "team/core/roles.h"
#include "team/core/task_assigner.h"
#include "team/core/task_list.h"
#include "team/core/team_snapshot.h"
#include "team/core/team_state.h"
#include "team/core/travel_cost.h"
