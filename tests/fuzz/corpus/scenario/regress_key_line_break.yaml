# Regression (fuzz_scenario): a quoted key with a line break made a two-line message.
scenario: t
"dura\ntion_s": 1
