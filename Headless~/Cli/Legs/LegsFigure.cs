using System;
using System.Collections.Generic;

namespace Touchdown.Cli
{
    /// <summary>Lays the <c>legs</c> panels out in one row (up to three per row) and writes the SVG document.</summary>
    internal static class LegsFigure
    {
        const double k_Gap = 12;
        const double k_Footer = 92;

        const string k_Style =
            "text{font-family:'DejaVu Sans',Verdana,Arial,sans-serif}"
            + ".title{font-size:16px;font-weight:bold;fill:#222}.small{font-size:11.5px}.legend{font-size:12px;fill:#333}"
            + ".tick{font-size:11px;fill:#666}.grid{stroke:#e6e6ea;stroke-width:1}.axis{stroke:#b8b8c4;stroke-width:1.2}"
            + ".halo{paint-order:stroke;stroke:#fff;stroke-width:3.5px;stroke-linejoin:round}";

        static readonly string[] s_Legend =
        {
            "The Landing Legs sample's rig (legs 0.44 + 0.44 m, hips 0.92 m above the soles) reaching for the fixed-step prediction's contact. "
                + "Outlines: moments before touchdown, the IK weight w easing in over the 0.25 s lead time.",
            "Orange: the predicted contact (ring, normal) and the two feet LandingFootPlacement spread along the surface and probed onto the ground. "
                + "Filled: the pose at touchdown; dashed grey: the collider.",
            "Dashed red: the crouch at its deepest (a third of the 0.35 s recovery after touchdown), its depth growing with the impact speed into the surface.",
        };

        public static string Render(List<LegScene> scenes, string source)
        {
            int columns = Math.Max(1, Math.Min(3, scenes.Count));
            int rows = (scenes.Count + columns - 1) / columns;
            double width = k_Gap + columns * (LegsPainter.Width + k_Gap);
            int legendLines = 0;
            foreach (string paragraph in s_Legend)
                legendLines += Wrap(paragraph, (int)((width - 2 * k_Gap) / 6.6)).Count;
            string footer = "Touchdown CLI legs \u00b7 " + source + " \u00b7 fixed-step prediction, LandingFootPlacement, TwoBoneIk \u00b7 y up, world units (m)";
            List<string> footerLines = Wrap(footer, (int)((width - 2 * k_Gap - 8) / 6.4)); // 11 px DejaVu Sans
            double height = k_Gap + rows * (LegsPainter.Height + k_Gap) + k_Footer + 17 * (legendLines - s_Legend.Length)
                + 14 * (footerLines.Count - 1);
            var svg = new Svg();
            svg.Raw("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + Svg.N(width) + "\" height=\"" + Svg.N(height)
                + "\" viewBox=\"0 0 " + Svg.N(width) + " " + Svg.N(height) + "\">");
            svg.Raw("<title>" + Svg.Escape("Touchdown Landing Legs: the leg pose at touchdown, " + source) + "</title>");
            svg.Raw("<style>" + k_Style + "</style>");
            svg.Rect(0, 0, width, height, "fill=\"#f3f3f6\"");
            for (int i = 0; i < scenes.Count; i++)
            {
                double x = k_Gap + (i % columns) * (LegsPainter.Width + k_Gap);
                double y = k_Gap + (i / columns) * (LegsPainter.Height + k_Gap);
                LegsPainter.Paint(svg, scenes[i], x, y, i);
            }
            double legend = k_Gap + rows * (LegsPainter.Height + k_Gap) + 10;
            int chars = (int)((width - 2 * k_Gap) / 6.6); // 12 px DejaVu Sans
            foreach (string paragraph in s_Legend)
            {
                foreach (string line in Wrap(paragraph, chars))
                {
                    svg.Text(k_Gap + 8, legend, line, "class=\"legend\"");
                    legend += 17;
                }
            }
            for (int i = 0; i < footerLines.Count; i++)
                svg.Text(k_Gap + 8, height - 12 - 14 * (footerLines.Count - 1 - i), footerLines[i], "class=\"tick\"");
            svg.Raw("</svg>");
            return svg.ToString();
        }

        static List<string> Wrap(string text, int width)
        {
            var lines = new List<string>();
            while (text.Length > width)
            {
                int cut = text.LastIndexOf(' ', width);
                if (cut <= 0) cut = width;
                lines.Add(text.Substring(0, cut));
                text = text.Substring(cut).TrimStart();
            }
            lines.Add(text);
            return lines;
        }
    }
}
