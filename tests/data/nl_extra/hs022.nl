g3 1 1 0	# problem unknown
 2 2 1 0 0 	# vars, constraints, objectives, ranges, eqns
 1 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 1 2 1 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 4 2 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o16
o5
v0
n2
C1
n0
O0 0
o0
o5
o0
v0
n-2
n2
o5
o0
v1
n-1
n2
x2
0 2
1 2
r
2 0
2 -2
b
3
3
k1
2
J0 2
0 0
1 1
J1 2
0 -1
1 -1
G0 2
0 0
1 0
