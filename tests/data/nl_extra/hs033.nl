g3 1 1 0	# problem unknown
 3 2 1 0 0 	# vars, constraints, objectives, ranges, eqns
 2 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 3 1 1 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 6 2 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o54
3
o5
v2
n2
o16
o5
v1
n2
o16
o5
v0
n2
C1
o54
3
o5
v0
n2
o5
v1
n2
o5
v2
n2
O0 0
o2
o2
o0
v0
n-1
o0
v0
n-2
o0
v0
n-3
x3
0 0
1 0
2 3
r
2 0
2 4
b
2 0
2 0
0 0 5
k2
2
4
J0 3
0 0
1 0
2 0
J1 3
0 0
1 0
2 0
G0 2
0 0
2 1
