hotbed_test(test_dem_unit SOURCES test_dem_unit.cpp COMPONENTS dem verification_dem LABELS unit)
hotbed_test(test_dem_verification SOURCES test_dem_verification.cpp COMPONENTS dem verification_dem LABELS verification)
hotbed_test(test_dem_energy_long SOURCES test_dem_energy_long.cpp COMPONENTS dem verification_dem LABELS verification TIMEOUT 600)
# Through the hotbed command: the verification cases run and pass (quick forms), a bad bench option is refused.
hotbed_cli_test(cli_verify_dem_quick LABELS cli verification COMMAND verify dem_restitution dem_hertz_contact dem_rolling --quick --no-files EXIT_CODE 0 REGEX "3 passed, 0 failed")
hotbed_cli_test(cli_bench_dem_bad_steps LABELS cli unit COMMAND bench dem --steps 0 EXIT_CODE 2 REGEX "steps")
# Threads: the same bits with the same and with different thread counts (a few seconds).
hotbed_test(test_dem_threads SOURCES test_dem_threads.cpp COMPONENTS dem LABELS unit)
# --threads and HOTBED_THREADS: a count out of range is refused with the allowed range (exit 2).
hotbed_cli_test(cli_bench_dem_bad_threads LABELS cli unit COMMAND bench dem --steps 1 --threads 0 EXIT_CODE 2 REGEX "threads.*1 - 64|threads.*1.*64")
hotbed_cli_test(cli_run_bad_threads LABELS cli unit COMMAND run --dry-run --no-files --threads 65 EXIT_CODE 2 REGEX "threads.*64")
hotbed_cli_test(cli_bench_dem_bad_hotbed_threads LABELS cli unit COMMAND bench dem --steps 1 EXIT_CODE 2 REGEX "HOTBED_THREADS = 'two'.*1 to 64")
set_tests_properties(cli_bench_dem_bad_hotbed_threads PROPERTIES ENVIRONMENT "HOTBED_THREADS=two")
