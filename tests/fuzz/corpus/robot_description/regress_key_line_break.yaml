# Regression (fuzz_robot_description): a quoted key with a line break made a two-line message.
name: x
"gravity\nmps2": [0, 0, -9.81]
