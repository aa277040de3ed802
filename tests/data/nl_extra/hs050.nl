g3 1 1 0	# problem unknown
 5 3 1 0 3 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 5 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 9 5 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
n0
C1
n0
C2
n0
O0 0
o54
4
o5
o0
v0
o2
n-1
v1
n2
o5
o0
v1
o2
n-1
v2
n2
o5
o0
v2
o2
n-1
v3
n4
o5
o0
v3
o2
n-1
v4
n2
x5
0 35
1 -31
2 11
3 5
4 -5
r
4 6
4 6
4 6
b
3
3
3
3
3
k4
1
3
6
8
J0 3
0 1
1 2
2 3
J1 3
1 1
2 2
3 3
J2 3
2 1
3 2
4 3
G0 5
0 0
1 0
2 0
3 0
4 0
