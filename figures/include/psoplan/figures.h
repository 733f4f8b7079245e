#pragma once
// psoplan figures: SVG figures for print of a world and its paths, of convergence, of a swarm.
#include "psoplan/figures/svg.h"
