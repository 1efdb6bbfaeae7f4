// common/team in one include: formation, costs, roles and the two assignment methods (no DDS).
#pragma once

#include "team/assignment.h"
#include "team/auction.h"
#include "team/field_geometry.h"
#include "team/formation.h"
#include "team/min_max_assignment.h"
#include "team/roles.h"
#include "team/task_assigner.h"
#include "team/task_list.h"
#include "team/team_snapshot.h"
#include "team/team_state.h"
#include "team/travel_cost.h"
