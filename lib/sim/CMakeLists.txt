hotbed_component(sim DIRS . DEPS core io dem gas thermal coupling closures)
