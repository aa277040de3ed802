g3 1 1 0	# problem unknown
 5 3 1 0 3 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 5 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 11 5 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
n0
C1
n0
C2
n0
O0 0
o2
n0.5
o54
5
o5
v0
n2
o5
v1
n2
o5
v2
n2
o5
v3
n2
o5
v4
n2
x5
0 1
1 1
2 1
3 1
4 1
r
4 2
4 1
4 3
b
2 0
2 0
2 0
2 0
2 0
k4
2
4
7
9
J0 3
0 1
1 1
2 1
J1 3
2 1
3 1
4 -1
J2 5
0 1
1 1
2 2
3 1
4 -1
G0 5
0 -1
1 -2
2 0
3 0
4 3
