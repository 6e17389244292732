namespace UnityEngine
{
    // Scripting Reference: Matrix4x4. Twin: column vectors, m[row, column]; only affine (TRS) matrices are made.
    public partial struct Matrix4x4
    {
        internal float m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23, m33; // the bottom row of an affine matrix is (0, 0, 0, m33 = 1)

        public static Matrix4x4 identity => new Matrix4x4 { m00 = 1f, m11 = 1f, m22 = 1f, m33 = 1f };
        public static Matrix4x4 TRS(Vector3 pos, Quaternion q, Vector3 s)
        {
            Vector3 cx = q.Rotate(new Vector3(s.x, 0f, 0f)), cy = q.Rotate(new Vector3(0f, s.y, 0f)), cz = q.Rotate(new Vector3(0f, 0f, s.z));
            return new Matrix4x4
            {
                m00 = cx.x, m10 = cx.y, m20 = cx.z,
                m01 = cy.x, m11 = cy.y, m21 = cy.z,
                m02 = cz.x, m12 = cz.y, m22 = cz.z,
                m03 = pos.x, m13 = pos.y, m23 = pos.z, m33 = 1f,
            };
        }
        public override bool Equals(object other) => other is Matrix4x4 m && m.m00.Equals(m00) && m.m01.Equals(m01) && m.m02.Equals(m02) && m.m03.Equals(m03)
            && m.m10.Equals(m10) && m.m11.Equals(m11) && m.m12.Equals(m12) && m.m13.Equals(m13) && m.m20.Equals(m20) && m.m21.Equals(m21)
            && m.m22.Equals(m22) && m.m23.Equals(m23) && m.m33.Equals(m33);
        public override int GetHashCode() => m00.GetHashCode() ^ m11.GetHashCode() ^ m03.GetHashCode() ^ m13.GetHashCode();
        public override string ToString() => string.Format(System.Globalization.CultureInfo.InvariantCulture,
            "{0:F5}\t{1:F5}\t{2:F5}\t{3:F5}\n{4:F5}\t{5:F5}\t{6:F5}\t{7:F5}\n{8:F5}\t{9:F5}\t{10:F5}\t{11:F5}\n0.00000\t0.00000\t0.00000\t1.00000\n",
            m00, m01, m02, m03, m10, m11, m12, m13, m20, m21, m22, m23);

        internal static Matrix4x4 Mul(Matrix4x4 a, Matrix4x4 b) => new Matrix4x4
        {
            m00 = a.m00 * b.m00 + a.m01 * b.m10 + a.m02 * b.m20, m01 = a.m00 * b.m01 + a.m01 * b.m11 + a.m02 * b.m21,
            m02 = a.m00 * b.m02 + a.m01 * b.m12 + a.m02 * b.m22, m03 = a.m00 * b.m03 + a.m01 * b.m13 + a.m02 * b.m23 + a.m03,
            m10 = a.m10 * b.m00 + a.m11 * b.m10 + a.m12 * b.m20, m11 = a.m10 * b.m01 + a.m11 * b.m11 + a.m12 * b.m21,
            m12 = a.m10 * b.m02 + a.m11 * b.m12 + a.m12 * b.m22, m13 = a.m10 * b.m03 + a.m11 * b.m13 + a.m12 * b.m23 + a.m13,
            m20 = a.m20 * b.m00 + a.m21 * b.m10 + a.m22 * b.m20, m21 = a.m20 * b.m01 + a.m21 * b.m11 + a.m22 * b.m21,
            m22 = a.m20 * b.m02 + a.m21 * b.m12 + a.m22 * b.m22, m23 = a.m20 * b.m03 + a.m21 * b.m13 + a.m22 * b.m23 + a.m23,
            m33 = 1f,
        };

        internal Vector3 MultiplyPoint(Vector3 p) => new Vector3(
            m00 * p.x + m01 * p.y + m02 * p.z + m03, m10 * p.x + m11 * p.y + m12 * p.z + m13, m20 * p.x + m21 * p.y + m22 * p.z + m23);

        internal Vector3 MultiplyVector(Vector3 v) => new Vector3(
            m00 * v.x + m01 * v.y + m02 * v.z, m10 * v.x + m11 * v.y + m12 * v.z, m20 * v.x + m21 * v.y + m22 * v.z);

        // The inverse of an affine matrix: the 3×3 part inverted by cofactors, the translation carried through it.
        internal Matrix4x4 AffineInverse
        {
            get
            {
                float c00 = m11 * m22 - m12 * m21, c01 = m02 * m21 - m01 * m22, c02 = m01 * m12 - m02 * m11;
                float c10 = m12 * m20 - m10 * m22, c11 = m00 * m22 - m02 * m20, c12 = m02 * m10 - m00 * m12;
                float c20 = m10 * m21 - m11 * m20, c21 = m01 * m20 - m00 * m21, c22 = m00 * m11 - m01 * m10;
                float det = m00 * c00 + m01 * c10 + m02 * c20;
                if (det == 0f)
                    return default;
                float inv = 1f / det;
                var r = new Matrix4x4
                {
                    m00 = c00 * inv, m01 = c01 * inv, m02 = c02 * inv,
                    m10 = c10 * inv, m11 = c11 * inv, m12 = c12 * inv,
                    m20 = c20 * inv, m21 = c21 * inv, m22 = c22 * inv, m33 = 1f,
                };
                Vector3 t = r.MultiplyVector(new Vector3(m03, m13, m23));
                r.m03 = -t.x; r.m13 = -t.y; r.m23 = -t.z;
                return r;
            }
        }
    }
}
