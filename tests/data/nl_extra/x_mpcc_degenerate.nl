g3 1 1 0	# problem unknown
 3 2 1 0 0 	# vars, constraints, objectives, ranges, eqns
 1 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 2 3 2 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 5 3 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o2
v0
v1
C1
n0
O0 0
o54
3
o5
o0
v0
n-1
n2
o5
o0
v1
n-2
n2
o5
o0
v2
n-0.5
n2
x3
0 1.0
1 1.0
2 0.5
r
1 0
2 1
b
2 0
2 0
3
k2
2
4
J0 2
0 0
1 0
J1 3
0 1
1 1
2 1
G0 3
0 0
1 0
2 0
