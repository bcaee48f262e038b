hotbed_test(test_core SOURCES test_core.cpp COMPONENTS core io sim verification_common LABELS unit)
hotbed_cli_test(cli_help LABELS cli unit COMMAND --help EXIT_CODE 0 REGEX "Subcommands")
hotbed_cli_test(cli_no_subcommand LABELS cli unit COMMAND EXIT_CODE 2 REGEX "subcommand")
hotbed_cli_test(cli_bad_option LABELS cli unit COMMAND scene keys --format yaml EXIT_CODE 2 REGEX "format")
hotbed_cli_test(cli_verify_unknown_case LABELS cli unit COMMAND verify no_such_case EXIT_CODE 2 REGEX "unknown verification case")
# verify --exclude: the case is left out of --all (and named as excluded in the report); without
# --all, with an unknown name, or leaving nothing to run, it is refused naming the option.
hotbed_cli_test(cli_verify_exclude_leaves_case_out LABELS cli unit
  COMMAND verify --all --category fixed_bed --exclude fixed_bed_identity --quick --no-files
  REGEX "PASS fixed_bed_vs_mol.*1 passed, 0 failed")
hotbed_cli_test(cli_verify_exclude_without_all LABELS cli unit
  COMMAND verify fixed_bed_vs_mol --exclude fixed_bed_identity EXIT_CODE 2 REGEX "--exclude.*use it with --all")
hotbed_cli_test(cli_verify_exclude_unknown LABELS cli unit
  COMMAND verify --all --exclude no_such_case EXIT_CODE 2 REGEX "--exclude.*no_such_case.*not a verification case")
hotbed_cli_test(cli_verify_exclude_everything LABELS cli unit
  COMMAND verify --all --category fixed_bed --exclude fixed_bed_identity --exclude fixed_bed_vs_mol
  EXIT_CODE 2 REGEX "--exclude.*leaves no case to run")
