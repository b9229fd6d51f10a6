cpm_case(case_bad_inputs cases/check_bad_inputs.py)
cpm_case(case_leave_out cases/check_leave_out.py)
cpm_case(case_inputs_smoke cases/check_inputs_smoke.py)
cpm_case(case_hydrostatic cases/check_hydrostatic.py)
cpm_case(case_dambreak cases/check_dambreak.py)
cpm_case(case_flume_flat cases/check_flume_flat.py)
# The flume cases run to their end but do not yet meet issue 3's figures (flat flume, L0 = 5 mm:
# crest 0.93 H at 10 h and 0.88 H at 20 h, celerity -2.05 %; breakwater at 10 mm: K_T 98.7 %, see
# docs/validation.md): slow and known-failing until then.
set_tests_properties(case_flume_flat PROPERTIES LABELS "case;slow")
cpm_case(case_flume_flat_long cases/check_flume_flat.py --variant long)
set_tests_properties(case_flume_flat_long PROPERTIES LABELS "case;slow")
cpm_case(case_solitary_coarse cases/check_solitary_coarse.py)
set_tests_properties(case_solitary_coarse PROPERTIES LABELS "case;slow")
cpm_case(case_restart cases/check_restart.py)
cpm_case(case_fields_output cases/check_fields_output.py)
cpm_case(case_stop_and_kill cases/check_stop_and_kill.py)
cpm_case(case_failures cases/check_failures.py)
cpm_case(case_gauge_window cases/check_gauge_window.py)
cpm_case(case_paddle_force cases/check_paddle_force.py)
cpm_case(case_thin_plate cases/check_thin_plate.py)
# Observed order of convergence (issue 5), the quick ladders of scripts/error_ladder.py.
cpm_case(case_order_hydrostatic cases/check_convergence.py --case hydrostatic)
cpm_case(case_order_dambreak cases/check_convergence.py --case dambreak)
cpm_case(case_order_standing_wave cases/check_convergence.py --case standing_wave)
cpm_case(case_order_solitary cases/check_convergence.py --case solitary)
# Stability suite (issue 5), the short versions of scripts/stability_suite.py.
cpm_case(case_stability cases/check_stability.py)
cpm_case(case_eddy_viscosity cases/check_eddy_viscosity.py)
