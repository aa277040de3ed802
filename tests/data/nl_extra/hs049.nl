g3 1 1 0	# problem unknown
 5 2 1 0 2 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 5 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 6 5 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
n0
C1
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
v2
n-1
n2
o5
o0
v3
n-1
n4
o5
o0
v4
n-1
n6
x5
0 10
1 7
2 2
3 -3
4 0.8
r
4 7
4 6
b
3
3
3
3
3
k4
1
2
4
5
J0 4
0 1
1 1
2 1
3 4
J1 2
2 1
4 5
G0 5
0 0
1 0
2 0
3 0
4 0
