# The paper's fluidized-bed study (`hotbed paper`): runs the cases, reads them back, draws, reports.
hotbed_component(paper DIRS . DEPS core io sim equilibrium)
