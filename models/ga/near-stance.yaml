# GA parameters of the sensitivity study's "initial population near the stance"
# (scripts/sensitivity.sh, variant init-stance): generation 0 starts around the scenario's own
# reflex -- its kp and the stance's angles as targets -- instead of uniformly within the ranges,
# each gene offset by 10 % of its search range (standard deviation). Schema: docs/evolve.md.
init_spread: 0.1
