# Checkpoints, resume and signals (issue 10 item 5; docs/robustness.md): a resumed run is
# bit-identical to an uninterrupted one, SIGTERM / SIGINT write a checkpoint and exit 143 / 130
# and the run resumes to completion. Refused checkpoints are in tests/bad_input/corpus/checkpoint.cases.
# TIMEOUTs are hang guards, generous because scripts/sanitize.sh --smoke runs these under ASan (5-10x slower).
hotbed_test(test_checkpoint SOURCES test_checkpoint.cpp COMPONENTS core io sim LABELS unit checkpoint TIMEOUT 400)
foreach(sig TERM INT)
  add_test(NAME checkpoint_signal_${sig}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signal_resume.sh $<TARGET_FILE:hotbed>
            ${CMAKE_CURRENT_SOURCE_DIR}/all_effects.toml ${CMAKE_CURRENT_BINARY_DIR}/signal_${sig} ${sig}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(checkpoint_signal_${sig} PROPERTIES LABELS "cli;unit;checkpoint" TIMEOUT 400)
endforeach()
