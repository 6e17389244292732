using System;

namespace UnityEngine
{
    // Scripting Reference: Quaternion. Twin: unit quaternions; Euler applies z, then x, then y (Unity's order), in degrees.
    public partial struct Quaternion
    {
        internal float x, y, z, w;

        internal Quaternion(float x, float y, float z, float w) { this.x = x; this.y = y; this.z = z; this.w = w; }

        public static Quaternion identity => new Quaternion(0f, 0f, 0f, 1f);
        public static Quaternion Euler(float x, float y, float z)
        {
            Quaternion qx = Axis(1f, 0f, 0f, x), qy = Axis(0f, 1f, 0f, y), qz = Axis(0f, 0f, 1f, z);
            return Mul(qy, Mul(qx, qz));
        }
        public static Quaternion Euler(Vector3 euler) => Euler(euler.x, euler.y, euler.z);
        public override bool Equals(object other) => other is Quaternion q && x.Equals(q.x) && y.Equals(q.y) && z.Equals(q.z) && w.Equals(q.w);
        public override int GetHashCode() => x.GetHashCode() ^ (y.GetHashCode() << 2) ^ (z.GetHashCode() >> 2) ^ (w.GetHashCode() >> 1);
        public override string ToString() => string.Format(System.Globalization.CultureInfo.InvariantCulture, "({0:F5}, {1:F5}, {2:F5}, {3:F5})", x, y, z, w);

        static Quaternion Axis(float ax, float ay, float az, float degrees)
        {
            double half = degrees * (Math.PI / 360.0);
            float s = (float)Math.Sin(half);
            return new Quaternion(ax * s, ay * s, az * s, (float)Math.Cos(half));
        }

        internal static Quaternion Mul(Quaternion a, Quaternion b) => new Quaternion(
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y + a.y * b.w + a.z * b.x - a.x * b.z,
            a.w * b.z + a.z * b.w + a.x * b.y - a.y * b.x,
            a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z);

        internal Quaternion Inverse => new Quaternion(-x, -y, -z, w);

        internal Vector3 Rotate(Vector3 v)
        {
            // v' = v + 2w(q × v) + 2 q × (q × v)
            float tx = 2f * (y * v.z - z * v.y), ty = 2f * (z * v.x - x * v.z), tz = 2f * (x * v.y - y * v.x);
            return new Vector3(v.x + w * tx + (y * tz - z * ty), v.y + w * ty + (z * tx - x * tz), v.z + w * tz + (x * ty - y * tx));
        }

        // Euler angles in Unity's convention (z, x, y applied in that order), each in [0, 360).
        internal Vector3 EulerAngles
        {
            get
            {
                float sx = 2f * (w * x - y * z);
                double ex, ey, ez;
                if (Math.Abs(sx) < 0.99999f)
                {
                    ex = Math.Asin(sx);
                    ey = Math.Atan2(2.0 * (x * z + w * y), 1.0 - 2.0 * (x * x + y * y));
                    ez = Math.Atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z));
                }
                else
                {
                    ex = Math.Sign(sx) * Math.PI / 2.0;
                    ey = Math.Atan2(-2.0 * (x * z - w * y), 1.0 - 2.0 * (y * y + z * z));
                    ez = 0.0;
                }
                return new Vector3(Wrap(ex), Wrap(ey), Wrap(ez));
            }
        }

        static float Wrap(double radians)
        {
            double degrees = radians * (180.0 / Math.PI);
            degrees %= 360.0;
            if (degrees < 0.0)
                degrees += 360.0;
            float f = (float)degrees;
            return f >= 360f ? 0f : f;
        }
    }
}
