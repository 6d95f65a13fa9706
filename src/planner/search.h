// Search algorithms over planner states: one a file in planner/search/.
//
//   search_algorithm.h  SearchAlgorithm, the base: limits, statistics, the run loop
//   breadth_first.h     BreadthFirstSearch (any successor generator: the lifted engine)
//   paper.h             PaperSearch (the paper's tree search over child AtomSpaces)
//   grounded_bfs.h      GroundedBreadthFirstSearch (packed states, goal perimeter)
//   state_space.h       StateSpace, what the heuristic searches see of an engine:
//                       GroundedSpace (packed states), LiftedSpace (the matcher)
//   best_first.h        BestFirstSearch (A*, weighted A*, greedy best-first)
//   hill_climbing.h     HillClimbing (FF's enforced hill-climbing, goal agenda)
//   anytime.h           AnytimeSearch (a first plan, then weighted A* for shorter ones)
//   state_registry.h, packed_states.h  the lifted and the grounded state tables
// The registry (search_factory.h) builds them by name; planner.h is the entry point.
#pragma once

#include "planner/search/anytime.h"
#include "planner/search/best_first.h"
#include "planner/search/breadth_first.h"
#include "planner/search/grounded_bfs.h"
#include "planner/search/hill_climbing.h"
#include "planner/search/packed_states.h"
#include "planner/search/paper.h"
#include "planner/search/portfolio.h"
#include "planner/search/search_algorithm.h"
#include "planner/search/state_registry.h"
#include "planner/search/state_space.h"
