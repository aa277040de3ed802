g3 1 1 0	# problem unknown
 2 5 1 0 0 	# vars, constraints, objectives, ranges, eqns
 4 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 2 2 2 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 10 2 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o0
o5
v0
n2
o5
v1
n2
C1
o0
o2
n9
o5
v0
n2
o5
v1
n2
C2
o5
v0
n2
C3
o5
v1
n2
C4
n0
O0 0
o0
o5
v0
n2
o5
v1
n2
x2
0 3
1 1
r
2 1
2 9
2 0
2 0
2 1
b
0 -50 50
0 -50 50
k1
5
J0 2
0 0
1 0
J1 2
0 0
1 0
J2 2
0 0
1 -1
J3 2
0 -1
1 0
J4 2
0 1
1 1
G0 2
0 0
1 0
