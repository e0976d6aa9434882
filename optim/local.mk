# optim/local.mk -- libopt: NLopt optimisation of isolator designs.
