cpm_case(case_bad_inputs cases/check_bad_inputs.py)
cpm_case(case_leave_out cases/check_leave_out.py)
cpm_case(case_inputs_smoke cases/check_inputs_smoke.py)
cpm_case(case_hydrostatic cases/check_hydrostatic.py)
cpm_case(case_dambreak cases/check_dambreak.py)
cpm_case(case_flume_flat cases/check_flume_flat.py)
# The long flat flume (40 h, ~9 min at 2 ranks), the coarse breakwater case at 1 and 2 ranks
# to 5 s with cpm.ppe_gather (~70 min; the two runs must be equal to the last bit) and
# case_rank_independence (below) are slow tests (CPM_SLOW=1 scripts/run_tests.sh). The paper's
# 2.5 mm case (input/solitary.yaml, ~1.5 h at 2 ranks) is a benchmark run, not a test: K_T 97.4 %,
# K_R 18.2 % on the committed inputs (docs/validation.md, Wave flume, session 46).
cpm_case(case_flume_flat_long cases/check_flume_flat.py --variant long)
set_tests_properties(case_flume_flat_long PROPERTIES LABELS "case;slow")
cpm_case(case_solitary_coarse cases/check_solitary_coarse.py)
set_tests_properties(case_solitary_coarse PROPERTIES LABELS "case;slow")
cpm_case(case_restart cases/check_restart.py)
# cpm.ppe_gather: the same state to the last bit at 1, 2, 3, 4 ranks and after a restart.
cpm_case(case_reproducible cases/check_reproducible.py)
cpm_case(case_fields_output cases/check_fields_output.py)
cpm_case(case_stop_and_kill cases/check_stop_and_kill.py)
cpm_case(case_failures cases/check_failures.py)
cpm_case(case_gauge_window cases/check_gauge_window.py)
cpm_case(case_paddle_force cases/check_paddle_force.py)
cpm_case(case_thin_plate cases/check_thin_plate.py)
cpm_case(case_enclosed_void cases/check_enclosed_void.py)
cpm_case(case_surface_sheet cases/check_surface_sheet.py)
# Observed order of convergence (issue 5), the quick ladders of scripts/error_ladder.py.
cpm_case(case_order_hydrostatic cases/check_convergence.py --case hydrostatic)
cpm_case(case_order_dambreak cases/check_convergence.py --case dambreak)
cpm_case(case_order_standing_wave cases/check_convergence.py --case standing_wave)
cpm_case(case_order_solitary cases/check_convergence.py --case solitary)
# K_T and K_R of a wave that does not break over a submerged block at 20 / 10 / 5 mm (~2.5 min):
# the paper's breaking case has no observed order at any spacing CI can afford (session 56).
cpm_case(case_order_breakwater cases/check_convergence.py --case breakwater_gentle)
cpm_case(case_solitary_travel cases/check_solitary_travel.py)
# scripts/scaling.py (strong and weak scaling tables): its arithmetic, and a tiny real study.
cpm_case(case_scaling cases/check_scaling.py)
# The 10 mm breakwater at 1 and 2 ranks (362 s in session 11): a slow test since session 17, to keep CI
# within its limit on a slow machine; the 1-against-2-rank checks in CI are case_hydrostatic's,
# case_dambreak's and the unit tests' at 1, 2 and 4 ranks.
# Session 20: with the walls' push-back at 0.25 L0 at the breakwater too, the 1- and 2-rank runs
# parted from t = 2.22 s over the breakwater's crest (K_T 98.3 / 103.0 %); since session 21 the
# inputs set parts.structures.min_distance 0.5 (walls 0.25): K_T 96.392 % at both, K_R 0.25 % apart,
# gauges within 3.8e-5 m to 2.8 s, 361 / 235 s (docs/validation.md, Wave flume, session 21).
cpm_case(case_rank_independence cases/check_rank_independence.py)
set_tests_properties(case_rank_independence PROPERTIES LABELS "case;slow")
# Stability suite (issue 5), the short versions of scripts/stability_suite.py.
cpm_case(case_stability cases/check_stability.py)
cpm_case(case_eddy_viscosity cases/check_eddy_viscosity.py)
cpm_case(case_implicit_viscosity cases/check_implicit_viscosity.py)
# parts.viscosity.k_epsilon: decaying turbulence in still water against its closed form, 1 and 2 ranks.
cpm_case(case_k_epsilon cases/check_k_epsilon.py)
cpm_case(case_density_relaxation cases/check_density_relaxation.py)
# parts.shifting.strain_length (the strain-rate floor of the local speed scale): exact where it
# does not act, the predicted shift at stagnation points, the same at 1 and 2 ranks.
cpm_case(case_shifting_strain cases/check_shifting_strain.py)
