# hotbed study: sweeps of scene values (each run a child `hotbed run`) and the cost-of-accuracy
# table and figure shared with the verification studies (docs/study.md).
hotbed_component(study DIRS . DEPS core io sim closures)
