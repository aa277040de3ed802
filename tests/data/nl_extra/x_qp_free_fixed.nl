g3 1 1 0	# problem unknown
 8 3 1 0 1 	# vars, constraints, objectives, ranges, eqns
 0 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 8 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 11 8 	# nonzeros in Jacobian, obj. gradient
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
12
o5
o0
v0
n1.5
n2
o2
n2
o5
o0
v1
n-1.5
n2
o2
n3
o5
o0
v2
n1.5
n2
o2
n4
o5
o0
v3
n-1.5
n2
o2
n5
o5
o0
v4
n1.5
n2
o2
n6
o5
o0
v5
n-1.5
n2
o2
n7
o5
o0
v6
n1.5
n2
o2
n8
o5
o0
v7
n-1.5
n2
o2
v0
v1
o2
o2
n0.5
v1
v6
o16
o2
v2
v3
o2
v4
v7
x8
0 0
1 0
2 2
3 0
4 1
5 0.5
6 0
7 -3
r
4 3
2 1
1 2
b
3
3
4 2.0
0 -1.0 1.0
2 0.0
4 0.5
1 4.0
4 -3.0
k7
2
4
5
6
8
9
10
J0 5
0 1
1 1
2 1
3 1
4 1
J1 3
0 1
5 1
6 -1
J2 3
1 1
4 2
7 1
G0 8
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
