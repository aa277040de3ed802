g3 1 1 0	# problem unknown
 5 3 1 0 3 	# vars, constraints, objectives, ranges, eqns
 3 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 4 5 4 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 8 5 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o0
o5
v1
n2
o5
v2
n3
C1
o16
o5
v2
n2
C2
o2
v0
v3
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
n3
o5
o0
v2
o2
n-1
v4
n4
o5
o0
v4
o2
n-1
v3
n4
x5
0 2
1 1.4142135623730951
2 -1
3 0.5
4 0.5857864376269049
r
4 3
4 1
4 1
b
3
3
3
3
3
k4
2
4
6
7
J0 3
0 1
1 0
2 0
J1 3
1 1
2 0
4 1
J2 2
0 0
3 0
G0 5
0 0
1 0
2 0
3 0
4 0
